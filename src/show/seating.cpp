// An avatar in its seat. The model frame is VRM 1.0's (+Y up, +Z forward, model.hpp), so
// turning the model frame onto the anchor's frame turns the avatar to face the anchor's +Z.
#include "mesen/show/seating.hpp"

#include <stdexcept>

#include <glm/gtc/matrix_transform.hpp>

namespace mesen::show {

using avatar::HumanoidBone;

glm::mat4 world_from_model_at_seat(const avatar::AvatarModel& model, const glm::mat4& world_from_seat_hips) {
  const int hips = model.humanoid.node(HumanoidBone::hips);
  if (hips < 0)
    throw std::runtime_error("avatar '" + model.source + "': it has no hips bone, so it cannot be seated (avatar-info lists its bones)");
  const glm::vec3 model_hips_m = glm::vec3(avatar::rest_model_from_node(model)[static_cast<size_t>(hips)][3]);
  return world_from_seat_hips * glm::translate(glm::mat4(1.0f), -model_hips_m);
}

void add_seated_pose(avatar::AvatarPose& pose) {
  const glm::vec3 x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
  // Thighs from hanging (−Y) to forward (+Z): −90° about +X; shins back to hanging: +90° in the
  // thigh's frame.
  for (const auto& [upper, lower] : {std::pair{HumanoidBone::leftUpperLeg, HumanoidBone::leftLowerLeg},
                                     std::pair{HumanoidBone::rightUpperLeg, HumanoidBone::rightLowerLeg}}) {
    pose.set_rotation(upper, glm::angleAxis(glm::radians(-90.0f), x));
    pose.set_rotation(lower, glm::angleAxis(glm::radians(90.0f), x));
  }
  // From the T-pose: upper arms 65° down (the left arm points +X, so −65° about +Z; the right
  // mirrored), forearms bent 70° forward toward the lap (about ±Y in the upper arm's frame).
  pose.set_rotation(HumanoidBone::leftUpperArm, glm::angleAxis(glm::radians(-65.0f), z));
  pose.set_rotation(HumanoidBone::rightUpperArm, glm::angleAxis(glm::radians(65.0f), z));
  pose.set_rotation(HumanoidBone::leftLowerArm, glm::angleAxis(glm::radians(-70.0f), y));
  pose.set_rotation(HumanoidBone::rightLowerArm, glm::angleAxis(glm::radians(70.0f), y));
}

}  // namespace mesen::show
