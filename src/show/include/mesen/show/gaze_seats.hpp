// The seated avatars as the gaze model sees them (gaze::GazeInputs): each torso at its avatar's
// chest, facing as the avatar faces, with the point between its eyes and the upper-body point
// others look at, all from the avatar's own bones in its seated pose.
#pragma once

#include <vector>

#include "mesen/avatar/model.hpp"
#include "mesen/avatar/pose.hpp"
#include "mesen/gaze/types.hpp"

namespace mesen::show {

struct GazeSeat {
  gaze::Pose world_from_torso;  // origin at the chest bone (else the spine); +Z the avatar's forward
  glm::dvec3 torso_eyes_m{0.0};   // between the eyes (the eye bones; else 8 cm above and in front of the head bone)
  glm::dvec3 torso_chest_m{0.0};  // the front of the chest: 10 cm ahead of the torso's origin
};

// One per avatar: avatars[k] posed by seated[k] (its seat's world_from_model and seated bones).
// Throws std::runtime_error naming an avatar that has neither chest nor spine, or no head.
std::vector<GazeSeat> gaze_seats(const std::vector<avatar::AvatarModel>& avatars,
                                 const std::vector<avatar::AvatarPose>& seated);

// The seats' face and chest points in the world, as GazeInputs::seats wants them.
std::vector<gaze::SeatPoints> seat_points(const std::vector<GazeSeat>& seats);

}  // namespace mesen::show
