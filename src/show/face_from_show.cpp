#include "mesen/show/face_from_show.hpp"

#include <algorithm>

#include <glm/gtc/quaternion.hpp>

namespace mesen::show {
namespace {

using avatar::HumanoidBone;

// Yaw about +Y turns +Z toward +X (the avatar's left); pitch up turns +Z toward +Y, about −X.
glm::quat head_turn(double yaw_deg, double pitch_deg, double share) {
  return glm::angleAxis(glm::radians(float(yaw_deg * share)), glm::vec3(0.0f, 1.0f, 0.0f)) *
         glm::angleAxis(glm::radians(float(-pitch_deg * share)), glm::vec3(1.0f, 0.0f, 0.0f));
}

void turn(avatar::AvatarPose& pose, HumanoidBone bone, const glm::quat& q) {
  const glm::quat before = pose.bone_rotations[static_cast<size_t>(bone)].value_or(glm::quat(1.0f, 0.0f, 0.0f, 0.0f));
  pose.set_rotation(bone, q * before);
}

}  // namespace

void apply_gaze(const gaze::GazeOutput& gaze, const avatar::AvatarModel& model, avatar::AvatarPose& pose) {
  const double neck_share = model.humanoid.has(HumanoidBone::neck) ? 0.4 : 0.0;
  if (neck_share > 0.0) turn(pose, HumanoidBone::neck, head_turn(gaze.head_yaw_deg, gaze.head_pitch_deg, neck_share));
  turn(pose, HumanoidBone::head, head_turn(gaze.head_yaw_deg, gaze.head_pitch_deg, 1.0 - neck_share));
  pose.look = avatar::LookAngles{float(0.5 * (gaze.left_eye.yaw_deg + gaze.right_eye.yaw_deg)),
                                 float(0.5 * (gaze.left_eye.pitch_deg + gaze.right_eye.pitch_deg))};
  float& blink = pose.expression_weights["blink"];
  blink = std::max(blink, float(std::clamp(gaze.eyelid_closure, 0.0, 1.0)));
}

void apply_visemes(const std::array<float, speech::kVisemeCount>& visemes, const avatar::AvatarModel& model,
                   avatar::AvatarPose& pose) {
  static constexpr std::array<const char*, speech::kVisemeCount> names = {"aa", "ih", "ou", "ee", "oh"};
  for (size_t v = 0; v < names.size(); ++v)
    if (model.find_expression(names[v]) >= 0) pose.expression_weights[names[v]] = std::clamp(visemes[v], 0.0f, 1.0f);
}

}  // namespace mesen::show
