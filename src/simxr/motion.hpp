// How one device moves: still, procedural idle (breathing sway and small turns, sums of sines
// with seeded phases), or keyframes (also what a recorded trace becomes). Pure: pose and
// velocity at time t, from the motion alone.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "quaternion.hpp"
#include "scenario.hpp"

namespace mesen::simxr {

struct Pose {
  Vec3 position;     // metres, stage
  Quat orientation;  // stage_from_device
};

struct Keyframe {
  double t_s = 0.0;
  Pose pose;
};

// Idle: the resting pose plus breathing (a sway of sway_m at breath_hz, mostly vertical) and
// slow small turns (yaw up to turn_rad, pitch and roll less), all in the device's own frame.
struct IdleMotion {
  double sway_m = 0.003;
  double breath_hz = 0.25;
  double turn_rad = 0.05236;  // 3°
  std::array<double, 7> phase_rad{};
};

struct Motion {
  enum class Kind { still, idle, keyframes };
  Kind kind = Kind::still;
  Pose base;  // still and idle: the resting pose
  IdleMotion idle;
  std::vector<Keyframe> keyframes;  // keyframes: at least one, times strictly increasing
};

// The idle phases for a device: fixed by the seed and the device's name, so two devices (and two
// seeds) differ, and a run repeats exactly.
std::array<double, 7> idle_phases(uint64_t seed, std::string_view device);

// Pose and velocity (stage coordinates) at t. Keyframes: linear position and slerp orientation
// between neighbours (the velocity of the segment [t_i, t_i+1) that holds t), held before the
// first and after the last with zero velocity. Idle: the analytic derivative of the sines.
DevicePose evaluate(const Motion& motion, double t_s);

}  // namespace mesen::simxr
