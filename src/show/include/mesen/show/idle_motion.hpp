// A seated avatar nobody drives (a seat played from a recording, an empty performer's chair): it
// breathes and sways a little instead of sitting still as a statue. Spine and chest pitch with the
// breath (0.25 Hz, ±1.2° in all), a slow sway of the torso (0.07 Hz, ±1.5° yaw, ±0.8° roll).
// Pure: time and a per-seat phase given in.
#pragma once

#include "mesen/avatar/pose.hpp"

namespace mesen::show {

// Composes the idle motion at time_s onto the spine and chest rotations already in pose.
void add_idle_motion(avatar::AvatarPose& pose, double time_s, double phase_rad);

}  // namespace mesen::show
