// Between two samples of a body: rotations along the shorter arc, positions straight, a value one
// side has and the other not taken from the nearer side. Shared by the seats' states a participant
// plays (remote_seat) and the tracking the studio plays (tracking_playout).
#pragma once

#include <algorithm>
#include <optional>

#include <glm/gtc/quaternion.hpp>

#include "mesen/gaze/types.hpp"

namespace mesen::app {

using gaze::blend_pose;
using gaze::slerp_short;

template <typename T, typename F>
std::optional<T> blend_optional(const std::optional<T>& a, const std::optional<T>& b, double u, F f) {
  if (a && b) return f(*a, *b, u);
  return u < 0.5 ? a : b;
}

}  // namespace mesen::app
