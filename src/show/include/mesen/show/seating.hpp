// Putting an avatar in a seat: its hips bone at the seat's hips anchor, facing as the anchor
// faces, in a seated pose (thighs forward, shins down, arms lowered to the lap).
#pragma once

#include <glm/glm.hpp>

#include "mesen/avatar/model.hpp"
#include "mesen/avatar/pose.hpp"

namespace mesen::show {

// world_from_model such that the avatar's rest hips (the humanoid hips bone's origin) land on
// world_from_seat_hips's origin and the avatar's +Z (VRM forward) along the anchor's +Z.
// Throws std::runtime_error naming the avatar when it has no hips bone.
glm::mat4 world_from_model_at_seat(const avatar::AvatarModel& model, const glm::mat4& world_from_seat_hips);

// Adds the seated pose's bone rotations (normalised: about the model axes, pose.hpp) to `pose`.
void add_seated_pose(avatar::AvatarPose& pose);

}  // namespace mesen::show
