// What a participant's devices say in one frame (DESIGN.md's TrackingSample), in the performer's
// own stage frame (OpenXR's LOCAL or STAGE space: metres, +Y up, the seated performer facing −Z):
// the headset, the chest tracker and the two controllers' grip poses, each only when tracked, the
// controllers' trigger and squeeze, and the measured gaze where the runtime has eye tracking.
#pragma once

#include <optional>

#include "mesen/gaze/types.hpp"

namespace mesen::show {

struct HandControls {
  double trigger = 0.0;  // 0 … 1
  double squeeze = 0.0;  // 0 … 1 (a Vive's grip button: 0 or 1)
};

struct TrackingSample {
  double time_s = 0.0;
  // The point between the eyes (OpenXR's VIEW space), −Z forward, +Y up.
  std::optional<gaze::Pose> head;
  std::optional<gaze::Pose> chest;  // the chest tracker's pose (waist as fallback)
  std::optional<gaze::Pose> left_grip, right_grip;  // OpenXR grip poses
  HandControls left, right;
  // The measured gaze direction in the head's frame (−Z ahead), unit length; none without eye
  // tracking or when the runtime says it is not valid.
  std::optional<glm::dvec3> gaze_in_head;
};

}  // namespace mesen::show
