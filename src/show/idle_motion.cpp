#include "mesen/show/idle_motion.hpp"

#include <cmath>

#include <glm/gtc/quaternion.hpp>

namespace mesen::show {
namespace {

constexpr double kTwoPi = 6.28318530717958647692;
constexpr double kRadPerDeg = kTwoPi / 360.0;

void compose(avatar::AvatarPose& pose, avatar::HumanoidBone bone, const glm::quat& q) {
  const glm::quat before = pose.bone_rotations[static_cast<size_t>(bone)].value_or(glm::quat(1.0f, 0.0f, 0.0f, 0.0f));
  pose.set_rotation(bone, q * before);
}

}  // namespace

void add_idle_motion(avatar::AvatarPose& pose, double time_s, double phase_rad) {
  const double breath_deg = 0.6 * std::sin(kTwoPi * 0.25 * time_s + phase_rad);  // per bone: ±1.2° over two
  const double sway = kTwoPi * 0.07 * time_s + 1.7 * phase_rad;
  const double yaw_deg = 0.75 * std::sin(sway), roll_deg = 0.4 * std::sin(0.8 * sway + 0.5);
  // Breathing in lifts the chest: a pitch up (about −X in the model frame, +Z forward).
  const glm::quat per_bone = glm::angleAxis(float(yaw_deg * kRadPerDeg), glm::vec3(0, 1, 0)) *
                             glm::angleAxis(float(-breath_deg * kRadPerDeg), glm::vec3(1, 0, 0)) *
                             glm::angleAxis(float(roll_deg * kRadPerDeg), glm::vec3(0, 0, 1));
  compose(pose, avatar::HumanoidBone::spine, per_bone);
  compose(pose, avatar::HumanoidBone::chest, per_bone);
}

}  // namespace mesen::show
