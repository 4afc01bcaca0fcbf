// Motions at time t (see motion.hpp): the idle model's sines and their derivatives, and
// keyframe interpolation with the velocity of the segment in use.
#include "motion.hpp"

#include <algorithm>
#include <numbers>

namespace mesen::simxr {
namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

// splitmix64 (Steele, Lea, Flood, "Fast splittable pseudorandom number generators", 2014):
// a well-mixed 64-bit sequence from any seed, identical on every platform.
uint64_t splitmix64(uint64_t& state) {
  uint64_t z = (state += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// FNV-1a: a stable hash of the device name (std::hash may differ between library versions).
uint64_t fnv1a(std::string_view text) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ull;
  }
  return h;
}

DevicePose to_device_pose(const Pose& pose, Vec3 linear_mps, Vec3 angular_radps) {
  DevicePose out;
  out.stage_from_device = {to_xr(pose.orientation), to_xr(pose.position)};
  out.linear_velocity_mps = to_xr(linear_mps);
  out.angular_velocity_radps = to_xr(angular_radps);
  return out;
}

// a · sin(ω t + φ) and its derivative.
struct Sine {
  double value;
  double rate;
};
Sine sine(double amplitude, double hz, double phase_rad, double t_s) {
  const double w = two_pi * hz;
  return {amplitude * std::sin(w * t_s + phase_rad), amplitude * w * std::cos(w * t_s + phase_rad)};
}

// Frequencies of the idle terms (Hz): slow enough to read as a calm seated person. The
// lateral sway and the turns are not multiples of the breath, so the motion does not repeat
// visibly within a show.
constexpr double lateral_sway_hz = 0.07;
constexpr double turn_hz_slow = 0.05;
constexpr double turn_hz_fast = 0.13;
constexpr double nod_hz = 0.08;
constexpr double tilt_hz = 0.06;

DevicePose evaluate_idle(const Motion& m, double t_s) {
  const IdleMotion& idle = m.idle;
  const auto& ph = idle.phase_rad;
  // Breathing: up and down, and half as much forward and back, lagging the rise by up to a
  // quarter breath; a slower lateral sway.
  const Sine up = sine(idle.sway_m, idle.breath_hz, ph[0], t_s);
  const Sine back = sine(0.5 * idle.sway_m, idle.breath_hz, ph[0] - 0.25 * ph[1], t_s);
  const Sine side = sine(0.5 * idle.sway_m, lateral_sway_hz, ph[2], t_s);
  const Vec3 offset{side.value, up.value, back.value};
  const Vec3 offset_rate{side.rate, up.rate, back.rate};
  // Turns: yaw from two sines (at most turn_rad together), pitch and roll smaller.
  const Sine yaw_a = sine(0.7 * idle.turn_rad, turn_hz_slow, ph[3], t_s);
  const Sine yaw_b = sine(0.3 * idle.turn_rad, turn_hz_fast, ph[4], t_s);
  const Sine pitch = sine(0.4 * idle.turn_rad, nod_hz, ph[5], t_s);
  const Sine roll = sine(0.2 * idle.turn_rad, tilt_hz, ph[6], t_s);
  const double yaw = yaw_a.value + yaw_b.value;
  const double yaw_rate = yaw_a.rate + yaw_b.rate;
  const Quat ry = axis_angle({0, 1, 0}, yaw);
  const Quat rx = axis_angle({1, 0, 0}, pitch.value);
  const Quat turn = ry * rx * axis_angle({0, 0, 1}, roll.value);
  // Angular velocity of Ry·Rx·Rz in the outer frame: each rate about its axis as turned by the
  // rotations before it.
  const Vec3 turn_rate = yaw_rate * Vec3{0, 1, 0} + pitch.rate * rotate(ry, {1, 0, 0}) +
                         roll.rate * rotate(ry * rx, {0, 0, 1});
  const Quat& base = m.base.orientation;
  const Pose pose{m.base.position + rotate(base, offset), normalized(base * turn)};
  return to_device_pose(pose, rotate(base, offset_rate), rotate(base, turn_rate));
}

DevicePose evaluate_keyframes(const std::vector<Keyframe>& keys, double t_s) {
  if (keys.empty()) return {};
  if (t_s <= keys.front().t_s) return to_device_pose(keys.front().pose, {}, {});
  if (t_s >= keys.back().t_s) return to_device_pose(keys.back().pose, {}, {});
  // The segment [a, b) with a.t_s ≤ t < b.t_s.
  const auto after = std::upper_bound(keys.begin(), keys.end(), t_s,
                                      [](double t, const Keyframe& k) { return t < k.t_s; });
  const Keyframe& b = *after;
  const Keyframe& a = *(after - 1);
  const double dt_s = b.t_s - a.t_s;
  const double s = (t_s - a.t_s) / dt_s;
  Quat qb = b.pose.orientation;
  if (dot(a.pose.orientation, qb) < 0.0) qb = {-qb.x, -qb.y, -qb.z, -qb.w};
  const Pose pose{lerp(a.pose.position, b.pose.position, s), slerp(a.pose.orientation, qb, s)};
  const Vec3 linear = (1.0 / dt_s) * (b.pose.position - a.pose.position);
  const Vec3 angular = (1.0 / dt_s) * rotation_vector(qb * conjugate(a.pose.orientation));
  return to_device_pose(pose, linear, angular);
}

}  // namespace

std::array<double, 7> idle_phases(uint64_t seed, std::string_view device) {
  uint64_t state = seed ^ fnv1a(device);
  std::array<double, 7> phases{};
  for (double& p : phases) p = two_pi * static_cast<double>(splitmix64(state) >> 11) * 0x1.0p-53;
  return phases;
}

DevicePose evaluate(const Motion& motion, double t_s) {
  switch (motion.kind) {
    case Motion::Kind::idle:
      return evaluate_idle(motion, t_s);
    case Motion::Kind::keyframes:
      return evaluate_keyframes(motion.keyframes, t_s);
    case Motion::Kind::still:
      break;
  }
  return to_device_pose(motion.base, {}, {});
}

}  // namespace mesen::simxr
