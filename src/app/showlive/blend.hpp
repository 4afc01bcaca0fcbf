// Between two samples of a body: rotations along the shorter arc, positions straight, a value one
// side has and the other not taken from the nearer side. Shared by the seats' states a participant
// plays (remote_seat) and the tracking the studio plays (tracking_playout).
#pragma once

#include <algorithm>
#include <optional>

#include <glm/gtc/quaternion.hpp>

#include "mesen/gaze/types.hpp"

namespace mesen::app {

inline glm::dquat slerp_short(const glm::dquat& a, glm::dquat b, double u) {
  if (glm::dot(a, b) < 0.0) b = -b;
  return glm::normalize(glm::slerp(a, b, u));
}

// Positions straight on (u > 1 carries them on along the step), rotations between the two.
inline gaze::Pose blend_pose(const gaze::Pose& p, const gaze::Pose& q, double u) {
  return gaze::Pose{p.position_m + (q.position_m - p.position_m) * u, slerp_short(p.orientation, q.orientation, std::clamp(u, 0.0, 1.0))};
}

template <typename T, typename F>
std::optional<T> blend_optional(const std::optional<T>& a, const std::optional<T>& b, double u, F f) {
  if (a && b) return f(*a, *b, u);
  return u < 0.5 ? a : b;
}

}  // namespace mesen::app
