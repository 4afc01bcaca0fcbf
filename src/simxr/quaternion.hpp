// Double-precision vectors and unit quaternions for the scenario's motions (the runtime's
// XrPosef math is pose_math.hpp): Euler angles in, slerp, and rotation vectors for velocities.
#pragma once

#include <cmath>

#include <openxr/openxr.h>

namespace mesen::simxr {

struct Vec3 {
  double x = 0.0, y = 0.0, z = 0.0;
};
inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline double length(Vec3 a) { return std::sqrt(dot(a, a)); }
inline Vec3 cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline Vec3 lerp(Vec3 a, Vec3 b, double s) { return a + s * (b - a); }

// x, y, z, w as XrQuaternionf orders them.
struct Quat {
  double x = 0.0, y = 0.0, z = 0.0, w = 1.0;
};
inline Quat operator*(Quat a, Quat b) {
  return {a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y, a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w, a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z};
}
inline Quat conjugate(Quat q) { return {-q.x, -q.y, -q.z, q.w}; }
inline double dot(Quat a, Quat b) { return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w; }
inline double norm(Quat q) { return std::sqrt(dot(q, q)); }
inline Quat normalized(Quat q) {
  const double n = norm(q);
  return {q.x / n, q.y / n, q.z / n, q.w / n};
}
inline Vec3 rotate(Quat q, Vec3 v) {
  const Quat r = q * Quat{v.x, v.y, v.z, 0.0} * conjugate(q);
  return {r.x, r.y, r.z};
}

// Rotation by angle_rad about a unit axis (right-handed).
inline Quat axis_angle(Vec3 axis, double angle_rad) {
  const double s = std::sin(0.5 * angle_rad);
  return {s * axis.x, s * axis.y, s * axis.z, std::cos(0.5 * angle_rad)};
}

// The scenario's orientation angles: yaw about +Y (positive turns left, from facing −Z towards
// −X), then pitch about the turned +X (positive looks up), then roll about the turned +Z
// (positive tilts the top of the head to the left): q = Ry(yaw) · Rx(pitch) · Rz(roll).
inline Quat from_yaw_pitch_roll(double yaw_rad, double pitch_rad, double roll_rad) {
  return axis_angle({0, 1, 0}, yaw_rad) * axis_angle({1, 0, 0}, pitch_rad) * axis_angle({0, 0, 1}, roll_rad);
}

// The rotation vector (axis · angle, |angle| ≤ π) of a unit quaternion: the shorter way round.
inline Vec3 rotation_vector(Quat q) {
  if (q.w < 0.0) q = {-q.x, -q.y, -q.z, -q.w};
  const double s = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
  if (s < 1e-12) return {2.0 * q.x, 2.0 * q.y, 2.0 * q.z};  // small angle: sin(θ/2) ≈ θ/2
  const double angle = 2.0 * std::atan2(s, q.w);
  return {q.x / s * angle, q.y / s * angle, q.z / s * angle};
}

inline Quat from_rotation_vector(Vec3 v) {
  const double angle = length(v);
  if (angle < 1e-12) return normalized({0.5 * v.x, 0.5 * v.y, 0.5 * v.z, 1.0});
  return axis_angle((1.0 / angle) * v, angle);
}

// Spherical linear interpolation along the shorter arc (q and −q are the same rotation):
// a at s = 0, b at s = 1, constant angular rate in between.
inline Quat slerp(Quat a, Quat b, double s) {
  if (dot(a, b) < 0.0) b = {-b.x, -b.y, -b.z, -b.w};
  const Vec3 delta = rotation_vector(b * conjugate(a));  // in the outer (stage) frame
  return normalized(from_rotation_vector(s * delta) * a);
}

inline XrVector3f to_xr(Vec3 v) { return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)}; }
inline XrQuaternionf to_xr(Quat q) {
  return {static_cast<float>(q.x), static_cast<float>(q.y), static_cast<float>(q.z), static_cast<float>(q.w)};
}

}  // namespace mesen::simxr
