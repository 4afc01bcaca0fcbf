// Landmarks and humanoid bones for one character. Measures are the host's at scale 1, in
// metres; a stylised frame of about 5.5 heads (anime proportions: big head, short torso).
#include "skeleton.hpp"

#include <cmath>
#include <stdexcept>

namespace mesen::assets {

Landmarks make_landmarks(const CharacterSpec& spec) {
  Landmarks lm;
  const float s = spec.scale;
  lm.s = s;
  const float hr = spec.head_radius_m * s;
  lm.head_radius_m = hr;
  lm.hips_m = {0.0F, 0.80F * s, 0.0F};
  lm.spine_m = {0.0F, 0.88F * s, 0.0F};
  lm.chest_m = {0.0F, 0.98F * s, 0.0F};
  lm.upper_chest_m = {0.0F, 1.08F * s, 0.0F};
  lm.neck_m = {0.0F, 1.20F * s, 0.0F};
  lm.head_m = {0.0F, 1.27F * s, 0.0F};
  lm.head_center_m = {0.0F, 1.27F * s + 0.9F * hr, 0.0F};
  lm.head_radii_m = glm::vec3(0.93F, 1.0F, 0.97F) * hr;
  lm.head_top_m = lm.head_center_m + glm::vec3(0.0F, hr, 0.0F);

  // Eyes: big and low on the face, as in anime; set into the skull so that about a third of
  // the eyeball stands proud of the surface (eyelids.cpp covers the rest).
  lm.eye_radius_m = spec.eye_size * hr;
  const float eye_x = 0.35F * hr;
  const float eye_dy = -0.05F * hr;
  const glm::vec3 r = lm.head_radii_m;
  const float surface_z = r.z * std::sqrt(1.0F - (eye_x / r.x) * (eye_x / r.x) - (eye_dy / r.y) * (eye_dy / r.y));
  lm.left_eye_m = lm.head_center_m + glm::vec3(eye_x, eye_dy, surface_z - 0.6F * lm.eye_radius_m);
  lm.mouth_y_m = lm.head_center_m.y - 0.52F * hr;

  lm.shoulder_y_m = 1.155F * s;
  lm.shoulder_joint_x_m = 0.03F * s;
  lm.upper_arm_x_m = 0.135F * s * spec.shoulder_width;
  lm.elbow_x_m = lm.upper_arm_x_m + 0.25F * s;
  lm.wrist_x_m = lm.elbow_x_m + 0.21F * s;
  lm.hand_tip_x_m = lm.wrist_x_m + 0.15F * s;

  lm.leg_x_m = 0.085F * s * spec.hip_width;
  lm.hip_joint_y_m = 0.74F * s;
  lm.knee_y_m = 0.41F * s;
  lm.ankle_y_m = 0.08F * s;
  lm.heel_z_m = -0.05F * s;
  lm.toes_z_m = 0.085F * s;
  lm.toe_tip_z_m = 0.15F * s;
  lm.neck_cut_y_m = 1.235F * s;
  return lm;
}

int Skeleton::index(std::string_view name) const {
  for (std::size_t k = 0; k < bones.size(); ++k)
    if (bones[k].name == name) return static_cast<int>(k);
  throw std::out_of_range("no bone named " + std::string(name));
}

namespace {

// VRM 1.0's finger bones (humanoid.md, "Fingers") laid in the mitten (kMitten): four chains side
// by side across its width, from knuckles about the palm's middle to just short of its rim, and
// the thumb along the mitten's thumb. Phalanges split a finger about 45 : 30 : 25, as in a hand.
template <typename Add>
void add_fingers(const Landmarks& lm, Add&& add) {
  const MittenShape& m = kMitten;
  const float s = lm.s;
  struct Finger {
    const char* name;
    float z;        // across the palm, in palm half-widths (+ toward the thumb)
    float knuckle;  // the knuckle's offset from the palm's centre, in palm half-lengths
  };
  const Finger fingers[] = {{"Index", 0.62F, 0.0F}, {"Middle", 0.21F, 0.03F}, {"Ring", -0.21F, 0.0F}, {"Little", -0.62F, -0.08F}};
  for (const float side : {1.0F, -1.0F}) {
    auto n = [&](const std::string& part) { return std::string(side > 0.0F ? "left" : "right") + part; };
    const glm::vec3 wrist{side * lm.wrist_x_m, lm.shoulder_y_m, 0.0F};
    auto at = [&](glm::vec3 in_hand_m) { return wrist + glm::vec3(side * in_hand_m.x, in_hand_m.y, in_hand_m.z) * s; };
    const glm::vec3 base = m.thumb_base_m, along = m.thumb_tip_m - m.thumb_base_m;
    add(n("ThumbMetacarpal").c_str(), n("Hand").c_str(), at(base - 0.15F * along), at(base + 0.3F * along));
    add(n("ThumbProximal").c_str(), n("ThumbMetacarpal").c_str(), at(base + 0.3F * along), at(base + 0.65F * along));
    add(n("ThumbDistal").c_str(), n("ThumbProximal").c_str(), at(base + 0.65F * along), at(m.thumb_tip_m));
    for (const Finger& f : fingers) {
      const glm::vec3 c = m.palm_center_m, r = m.palm_radii_m;
      const float knuckle_x = c.x + r.x * f.knuckle;
      const float tip_x = c.x + r.x * std::sqrt(1.0F - f.z * f.z) - 0.006F;  // the rim, less a finger pad
      auto joint = [&](float t) { return at({knuckle_x + t * (tip_x - knuckle_x), c.y, f.z * r.z}); };
      const std::string proximal = n(std::string(f.name) + "Proximal"), intermediate = n(std::string(f.name) + "Intermediate");
      add(proximal.c_str(), n("Hand").c_str(), joint(0.0F), joint(0.45F));
      add(intermediate.c_str(), proximal.c_str(), joint(0.45F), joint(0.75F));
      add(n(std::string(f.name) + "Distal").c_str(), intermediate.c_str(), joint(0.75F), joint(1.0F));
    }
  }
}

}  // namespace

Skeleton make_skeleton(const Landmarks& lm) {
  Skeleton sk;
  auto add = [&](const char* name, const char* parent, glm::vec3 joint_m, glm::vec3 tail_m) {
    Bone b;
    b.name = name;
    b.parent = parent ? sk.index(parent) : -1;
    b.joint_m = joint_m;
    b.tail_m = tail_m;
    sk.bones.push_back(b);
  };
  add("hips", nullptr, lm.hips_m, lm.spine_m);
  add("spine", "hips", lm.spine_m, lm.chest_m);
  add("chest", "spine", lm.chest_m, lm.upper_chest_m);
  add("upperChest", "chest", lm.upper_chest_m, lm.neck_m);
  add("neck", "upperChest", lm.neck_m, lm.head_m);
  add("head", "neck", lm.head_m, lm.head_top_m);
  const glm::vec3 forward{0.0F, 0.0F, lm.eye_radius_m};
  const glm::vec3 mirror{-1.0F, 1.0F, 1.0F};
  add("leftEye", "head", lm.left_eye_m, lm.left_eye_m + forward);
  add("rightEye", "head", lm.left_eye_m * mirror, lm.left_eye_m * mirror + forward);
  for (const float side : {1.0F, -1.0F}) {
    const bool left = side > 0.0F;
    auto n = [&](const char* part) { return std::string(left ? "left" : "right") + part; };
    const float y = lm.shoulder_y_m;
    add(n("Shoulder").c_str(), "upperChest", {side * lm.shoulder_joint_x_m, y, 0.0F}, {side * lm.upper_arm_x_m, y, 0.0F});
    add(n("UpperArm").c_str(), n("Shoulder").c_str(), {side * lm.upper_arm_x_m, y, 0.0F}, {side * lm.elbow_x_m, y, 0.0F});
    add(n("LowerArm").c_str(), n("UpperArm").c_str(), {side * lm.elbow_x_m, y, 0.0F}, {side * lm.wrist_x_m, y, 0.0F});
    add(n("Hand").c_str(), n("LowerArm").c_str(), {side * lm.wrist_x_m, y, 0.0F}, {side * lm.hand_tip_x_m, y, 0.0F});
  }
  for (const float side : {1.0F, -1.0F}) {
    const bool left = side > 0.0F;
    auto n = [&](const char* part) { return std::string(left ? "left" : "right") + part; };
    const float x = side * lm.leg_x_m;
    const float toes_y = 0.03F * lm.s;
    add(n("UpperLeg").c_str(), "hips", {x, lm.hip_joint_y_m, 0.0F}, {x, lm.knee_y_m, 0.0F});
    add(n("LowerLeg").c_str(), n("UpperLeg").c_str(), {x, lm.knee_y_m, 0.0F}, {x, lm.ankle_y_m, 0.0F});
    add(n("Foot").c_str(), n("LowerLeg").c_str(), {x, lm.ankle_y_m, 0.0F}, {x, toes_y, lm.toes_z_m});
    add(n("Toes").c_str(), n("Foot").c_str(), {x, toes_y, lm.toes_z_m}, {x, toes_y, lm.toe_tip_z_m});
  }
  add_fingers(lm, add);
  return sk;
}

}  // namespace mesen::assets
