// Seat placement for simulations.
#include "gazesim/layout.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mesen::app {

SeatLayout circle_layout(int seats, double radius_m, double audience_turn_deg) {
  SeatLayout layout;
  for (int k = 0; k < seats; ++k) {
    // Seat 0 on the left (−X), seat 1 on the right for two seats; the camera looks from +Z.
    const double angle = std::numbers::pi + 2.0 * std::numbers::pi * k / std::max(seats, 1);
    const glm::dvec3 position{radius_m * std::cos(angle), 1.0, radius_m * std::sin(angle)};
    // Face the centre: +Z of the torso points at (0, y, 0).
    double yaw = std::atan2(-position.x, -position.z);
    if (seats == 2) {
      // Open both toward the camera (+Z): seat 0 turns left of centre, seat 1 right.
      const double turn = audience_turn_deg * std::numbers::pi / 180.0;
      yaw += (k == 0 ? -turn : turn);
    }
    gaze::Pose pose;
    pose.position_m = position;
    pose.orientation = glm::angleAxis(yaw, glm::dvec3{0.0, 1.0, 0.0});
    layout.world_from_torso.push_back(pose);
  }
  return layout;
}

glm::dvec3 world_point(const gaze::Pose& world_from_torso, const glm::dvec3& torso_m) {
  return world_from_torso.position_m + world_from_torso.orientation * torso_m;
}

}  // namespace mesen::app
