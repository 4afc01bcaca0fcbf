// The field of view of each simulated eye, as xrLocateViews reports it and the visibility mask
// is drawn in: ±45° vertically, and horizontally the angle whose tangent keeps square pixels at
// the scenario's image size (tan = width/height · tan 45°).
#pragma once

#include <openxr/openxr.h>

#include <cmath>
#include <numbers>

#include "scenario.hpp"

namespace mesen::simxr {

inline XrFovf eye_fov(const Scenario& scenario) {
  const float half_vertical_rad = std::numbers::pi_v<float> / 4.0f;
  const float half_horizontal_rad =
      std::atan(static_cast<float>(scenario.eye_width_px) / static_cast<float>(scenario.eye_height_px));
  return {-half_horizontal_rad, half_horizontal_rad, half_vertical_rad, -half_vertical_rad};
}

}  // namespace mesen::simxr
