// Where the simulated people sit: torsos on a circle facing its centre, each turned a little
// toward the audience (a talk-show's conversational angle), plus a broadcast camera.
#pragma once

#include <optional>
#include <vector>

#include "mesen/gaze/types.hpp"

namespace mesen::app {

struct SeatLayout {
  std::vector<gaze::Pose> world_from_torso;
  glm::dvec3 torso_eyes_m{0.0, 0.45, 0.08};   // eyes above the chest tracker (seated adult)
  glm::dvec3 torso_chest_m{0.0, 0.05, 0.12};  // the upper-body point others look at
  glm::dvec3 camera_world_m{0.0, 1.2, 3.0};
  int seats() const { return static_cast<int>(world_from_torso.size()); }
};

// seats on a circle of the given radius at chest height 1.0 m; with two seats, both turn
// `audience_turn_deg` toward the camera at +Z.
SeatLayout circle_layout(int seats, double radius_m = 0.8, double audience_turn_deg = 20.0);

glm::dvec3 world_point(const gaze::Pose& world_from_torso, const glm::dvec3& torso_m);

}  // namespace mesen::app
