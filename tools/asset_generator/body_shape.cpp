// The shapes of a character: torso, limbs, hands, shoes, head, face and hair as implicit
// parts around the landmarks. Measures at scale 1 in metres, the head's in head radii (hr).
#include <cmath>

#include "body.hpp"

namespace mesen::assets {
namespace {

struct Builder {
  const Skeleton& sk;
  Body body;

  Part& add(const char* name, Shape shape, Slot material, float blend_m, std::initializer_list<const char*> bones) {
    Part part;
    part.name = name;
    part.shape = shape;
    part.material = material;
    part.blend_m = blend_m;
    for (const char* b : bones) part.bones.push_back(sk.index(b));
    body.parts.push_back(part);
    return body.parts.back();
  }
};

std::string sided(float side, const char* bone) { return std::string(side > 0.0F ? "left" : "right") + bone; }

void add_torso(Builder& b, const CharacterSpec& spec, const Landmarks& lm) {
  const float s = lm.s;
  const float g = spec.torso_girth;
  const float w = spec.shoulder_width;
  const float hw = spec.hip_width;
  b.add("pelvis", ellipsoid(lm.hips_m + glm::vec3(0.0F, -0.01F * s, 0.0F), glm::vec3(0.135F * hw, 0.10F, 0.095F) * s),
        Slot::bottom, 0.0F, {"hips", "spine", "leftUpperLeg", "rightUpperLeg"});
  b.add("belly", ellipsoid({0.0F, 0.92F * s, 0.004F * s}, glm::vec3(0.125F * g, 0.12F, 0.088F * g) * s), Slot::top,
        0.04F * s, {"hips", "spine", "chest"});
  b.add("chest", ellipsoid({0.0F, 1.045F * s, 0.0F}, glm::vec3(0.14F * g * w, 0.12F, 0.098F * g) * s), Slot::top,
        0.05F * s, {"spine", "chest", "upperChest"});
  for (const float side : {1.0F, -1.0F}) {
    const glm::vec3 inner{0.0F, lm.shoulder_y_m - 0.01F * s, -0.005F * s};
    const glm::vec3 outer{side * lm.upper_arm_x_m, lm.shoulder_y_m, 0.0F};
    b.add("shoulder", cone(inner, outer, 0.06F * s, 0.055F * s * spec.limb_girth), Slot::top, 0.05F * s,
          {"upperChest", sided(side, "Shoulder").c_str(), sided(side, "UpperArm").c_str()});
  }
  b.add("neck", cone(lm.neck_m - glm::vec3(0.0F, 0.05F * s, 0.005F * s), lm.head_m + glm::vec3(0.0F, 0.05F * s, 0.0F),
                     0.047F * s, 0.043F * s),
        Slot::skin, 0.025F * s, {"upperChest", "neck", "head"});
  if (spec.top == TopStyle::hoodie) {
    // The hood lies folded on the upper back, a soft roll behind the neck.
    b.add("hood", ellipsoid({0.0F, lm.shoulder_y_m + 0.03F * s, -0.078F * s}, glm::vec3(0.125F, 0.06F, 0.07F) * s),
          Slot::top, 0.03F * s, {"upperChest", "neck"});
  }
}

void add_limbs(Builder& b, const CharacterSpec& spec, const Landmarks& lm) {
  const float s = lm.s;
  const float lg = spec.limb_girth;
  const float y = lm.shoulder_y_m;
  for (const float side : {1.0F, -1.0F}) {
    const std::string shoulder = sided(side, "Shoulder"), upper = sided(side, "UpperArm"),
                      lower = sided(side, "LowerArm"), hand = sided(side, "Hand");
    b.add("upper_arm", cone({side * (lm.upper_arm_x_m - 0.02F * s), y, 0.0F}, {side * lm.elbow_x_m, y, 0.0F}, 0.050F * s * lg,
                            0.040F * s * lg),
          Slot::top, 0.03F * s, {shoulder.c_str(), upper.c_str(), lower.c_str()});
    b.add("lower_arm", cone({side * lm.elbow_x_m, y, 0.0F}, {side * (lm.wrist_x_m - 0.005F * s), y, 0.0F}, 0.040F * s * lg,
                            0.034F * s * lg),
          Slot::top, 0.015F * s, {upper.c_str(), lower.c_str(), hand.c_str()});
    // Mitten hands (palm down in the T-pose) with a thumb toward the front: fingers would be
    // finer than the body's 1 cm mesh, so the finger bones bend strips of the mitten instead.
    const glm::vec3 wrist{side * lm.wrist_x_m, y, 0.0F};
    b.add("wrist", cone(wrist - glm::vec3(side * 0.01F * s, 0.0F, 0.0F), wrist + glm::vec3(side * 0.03F * s, 0.0F, 0.0F),
                        0.028F * s * lg, 0.03F * s * lg),
          Slot::skin, 0.01F * s, {lower.c_str(), hand.c_str()});
    // The finger bones share the hand's skin (skin_weights.cpp splits the hand's weight).
    const MittenShape& m = kMitten;
    b.add("palm", ellipsoid(wrist + glm::vec3(side * m.palm_center_m.x * s, m.palm_center_m.y * s, 0.0F), m.palm_radii_m * s),
          Slot::skin, 0.02F * s, {hand.c_str()});
    b.add("thumb",
          cone(wrist + glm::vec3(side * m.thumb_base_m.x, m.thumb_base_m.y, m.thumb_base_m.z) * s,
               wrist + glm::vec3(side * m.thumb_tip_m.x, m.thumb_tip_m.y, m.thumb_tip_m.z) * s, m.thumb_base_radius_m * s,
               m.thumb_tip_radius_m * s),
          Slot::skin, 0.012F * s, {hand.c_str()});
  }
  for (const float side : {1.0F, -1.0F}) {
    const std::string upper = sided(side, "UpperLeg"), lower = sided(side, "LowerLeg"), foot = sided(side, "Foot"),
                      toes = sided(side, "Toes");
    const float x = side * lm.leg_x_m;
    b.add("upper_leg", cone({x, lm.hip_joint_y_m + 0.03F * s, 0.0F}, {x, lm.knee_y_m, 0.0F}, 0.074F * s * lg, 0.054F * s * lg),
          Slot::bottom, 0.04F * s, {"hips", upper.c_str(), lower.c_str()});
    b.add("lower_leg", cone({x, lm.knee_y_m, 0.0F}, {x, lm.ankle_y_m + 0.03F * s, 0.0F}, 0.054F * s * lg, 0.046F * s * lg),
          Slot::bottom, 0.02F * s, {upper.c_str(), lower.c_str(), foot.c_str()});
    const float length_m = lm.toe_tip_z_m - lm.heel_z_m;
    const float half_y = 0.042F * s;
    b.add("shoe", round_box({x, half_y, lm.heel_z_m + 0.5F * length_m}, {0.045F * s, half_y, 0.5F * length_m}, 0.03F * s),
          Slot::shoes, 0.02F * s, {lower.c_str(), foot.c_str()});
    b.add("toe_cap", ellipsoid({x, 0.045F * s, lm.toe_tip_z_m - 0.045F * s}, glm::vec3(0.05F, 0.045F, 0.06F) * s), Slot::shoes,
          0.02F * s, {foot.c_str(), toes.c_str()});
  }
}

void add_head(Builder& b, const Landmarks& lm) {
  const float hr = lm.head_radius_m;
  const glm::vec3 c = lm.head_center_m;
  b.add("skull", ellipsoid(c, lm.head_radii_m), Slot::skin, 0.02F * hr, {"head"});
  // A soft, slightly pointed chin and full cheeks: the anime face's inverted egg.
  b.add("jaw", ellipsoid(c + glm::vec3(0.0F, -0.48F, 0.28F) * hr, glm::vec3(0.62F, 0.5F, 0.6F) * hr), Slot::skin, 0.25F * hr,
        {"head"});
  b.add("chin", ellipsoid(c + glm::vec3(0.0F, -0.78F, 0.42F) * hr, glm::vec3(0.28F, 0.22F, 0.3F) * hr), Slot::skin, 0.2F * hr,
        {"head"});
  b.add("nose", ellipsoid(c + glm::vec3(0.0F, -0.24F, 0.93F) * hr, glm::vec3(0.07F, 0.13F, 0.09F) * hr), Slot::skin, 0.06F * hr,
        {"head"});
  for (const float side : {1.0F, -1.0F})
    b.add("ear", ellipsoid(c + glm::vec3(side * 0.9F, -0.1F, -0.05F) * hr, glm::vec3(0.12F, 0.26F, 0.17F) * hr), Slot::skin,
          0.05F * hr, {"head"});
  // Eye sockets, a little larger than the eyelids (eyelids.cpp) so the lids sit in front.
  for (const float side : {1.0F, -1.0F}) {
    Part& socket = b.add("eye_socket", sphere(lm.left_eye_m * glm::vec3(side, 1.0F, 1.0F), 1.12F * lm.eye_radius_m),
                         Slot::skin, 0.03F * hr, {"head"});
    socket.carve = true;
  }
}

void add_hair(Builder& b, const CharacterSpec& spec, const Landmarks& lm) {
  const float hr = lm.head_radius_m;
  const glm::vec3 c = lm.head_center_m;
  if (spec.hair == HairStyle::short_side_part) {
    // A cap over the skull down to a hairline that runs from the forehead to the nape.
    Part& cap = b.add("hair_cap", ellipsoid(c + glm::vec3(0.0F, 0.06F, -0.04F) * hr, lm.head_radii_m * glm::vec3(1.1F, 1.08F, 1.1F)),
                      Slot::hair, 0.02F * hr, {"head"});
    // The hairline runs from 0.5 hr above the centre at the forehead to 0.55 hr below at the nape.
    const float slope = 0.525F;
    cap.clip = HalfSpace{c + glm::vec3(0.0F, -0.025F * hr, 0.0F), glm::vec3(0.0F, -1.0F, slope)};
    // A swept quiff over the right brow (the side part on the left) and volume at the crown.
    b.add("quiff", ellipsoid(c + glm::vec3(-0.18F, 0.66F, 0.55F) * hr, glm::vec3(0.7F, 0.32F, 0.42F) * hr), Slot::hair, 0.12F * hr,
          {"head"});
    b.add("quiff_tip", ellipsoid(c + glm::vec3(-0.52F, 0.5F, 0.68F) * hr, glm::vec3(0.32F, 0.2F, 0.26F) * hr), Slot::hair,
          0.1F * hr, {"head"});
    b.add("crown", ellipsoid(c + glm::vec3(0.05F, 0.55F, -0.35F) * hr, glm::vec3(0.85F, 0.5F, 0.7F) * hr), Slot::hair, 0.1F * hr,
          {"head"});
    for (const float side : {1.0F, -1.0F})
      b.add("sideburn", ellipsoid(c + glm::vec3(side * 0.9F, 0.12F, 0.12F) * hr, glm::vec3(0.15F, 0.35F, 0.3F) * hr), Slot::hair,
            0.05F * hr, {"head"});
    return;
  }
  // A bob: a shell round the head, open for the face and cut level just above the jaw line,
  // with a scalloped fringe and a ponytail tied high at the back.
  Part& shell = b.add("hair_bob", ellipsoid(c + glm::vec3(0.0F, 0.06F, -0.05F) * hr, lm.head_radii_m * glm::vec3(1.16F, 1.12F, 1.14F)),
                      Slot::hair, 0.02F * hr, {"head"});
  shell.cut = round_box(c + glm::vec3(0.0F, -0.55F, 0.95F) * hr, glm::vec3(0.64F, 0.8F, 0.65F) * hr, 0.25F * hr);
  shell.clip = HalfSpace{c + glm::vec3(0.0F, -0.62F, 0.0F) * hr, glm::vec3(0.0F, -1.0F, -0.25F)};
  for (const float x : {-0.42F, 0.0F, 0.42F})
    b.add("fringe", ellipsoid(c + glm::vec3(x, 0.45F - 0.08F * std::abs(x), 0.86F) * hr, glm::vec3(0.3F, 0.2F, 0.16F) * hr),
          Slot::hair, 0.06F * hr, {"head"});
  b.add("ponytail_tie", ellipsoid(c + glm::vec3(0.0F, 0.18F, -1.1F) * hr, glm::vec3(0.2F, 0.18F, 0.16F) * hr), Slot::tie,
        0.04F * hr, {"head"});
  b.add("ponytail", ellipsoid(c + glm::vec3(0.0F, -0.3F, -1.28F) * hr, glm::vec3(0.3F, 0.62F, 0.28F) * hr), Slot::hair,
        0.08F * hr, {"head"});
  b.add("ponytail_tip", ellipsoid(c + glm::vec3(0.0F, -0.95F, -1.22F) * hr, glm::vec3(0.16F, 0.3F, 0.16F) * hr), Slot::hair,
        0.1F * hr, {"head"});
}

bool is_torso(const Part& part) {
  return part.name == "belly" || part.name == "chest" || part.name == "shoulder" || part.name == "pelvis";
}

}  // namespace

Body make_body(const CharacterSpec& spec, const Landmarks& lm, const Skeleton& sk) {
  Builder b{sk, {}};
  add_torso(b, spec, lm);
  add_limbs(b, spec, lm);
  add_head(b, lm);
  add_hair(b, spec, lm);
  return std::move(b.body);
}

Slot material_at(const CharacterSpec& spec, const Landmarks& lm, const Body& body, glm::vec3 p) {
  const Part& part = body.parts[static_cast<std::size_t>(body.nearest_part(p))];
  const float s = lm.s;
  const float ax = std::abs(p.x);
  if (part.name == "shoe" || part.name == "toe_cap") return p.y < 0.016F * s ? Slot::sole : Slot::shoes;
  if (spec.top == TopStyle::suit_jacket) {
    if (part.name == "pelvis" && p.y > lm.hips_m.y + 0.015F * s) return Slot::top;  // the jacket's skirt
    if (part.name == "lower_arm" && ax > lm.wrist_x_m - 0.03F * s) return Slot::shirt;  // shirt cuffs
    if (is_torso(part) && p.z > 0.0F) {
      // An open jacket: a V of shirt from the chest up, a tie down its middle, dark lapels
      // along the V's edges.
      const float v_bottom_y = 0.95F * s;
      const float v_half_width_m = (p.y - v_bottom_y) * 0.42F;
      if (p.y > v_bottom_y && ax < v_half_width_m) {
        const float tie_half_m = (p.y > 1.12F * s ? 0.016F : 0.012F + 0.04F * (p.y - v_bottom_y)) * s;
        return ax < tie_half_m ? Slot::tie : Slot::shirt;
      }
      if (p.y > v_bottom_y - 0.02F * s && ax < v_half_width_m + 0.028F * s) return Slot::top_trim;
    }
    if (part.name == "neck" && p.y < lm.neck_m.y - 0.015F * s && p.z > -0.02F * s) return Slot::shirt;  // collar
    return part.material;
  }
  // Hoodie.
  if (part.name == "lower_arm" && ax > lm.wrist_x_m - 0.04F * s) return Slot::top_trim;  // ribbed cuffs
  if (part.name == "pelvis" && p.y > lm.hips_m.y + 0.035F * s) return Slot::top_trim;   // ribbed hem
  if (part.name == "belly" && p.y < lm.hips_m.y + 0.06F * s) return Slot::top_trim;
  if (is_torso(part) && p.z > 0.0F) {
    const float y0 = 0.87F * s, y1 = 0.97F * s;
    if (p.y > y0 && p.y < y1 && ax < 0.1F * s - (p.y - y0) * 0.3F) return Slot::top_trim;  // the front pocket
    if (p.y > 0.99F * s && p.y < lm.shoulder_y_m && std::abs(ax - 0.036F * s) < 0.006F * s) return Slot::shirt;  // drawstrings
  }
  if (part.name == "hood" && p.y > lm.shoulder_y_m + 0.06F * s) return Slot::top_trim;  // the hood's inside shows
  return part.material;
}

}  // namespace mesen::assets
