// Rigid transforms as XrPosef (a_from_b maps b's coordinates into a): compose, invert, check.
#pragma once

#include <cmath>

#include <openxr/openxr.h>

namespace mesen::simxr {

inline XrQuaternionf multiply(const XrQuaternionf& a, const XrQuaternionf& b) {
  return {a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y, a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w, a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z};
}

inline XrQuaternionf conjugate(const XrQuaternionf& q) { return {-q.x, -q.y, -q.z, q.w}; }

inline XrVector3f rotate(const XrQuaternionf& q, const XrVector3f& v) {
  const XrQuaternionf p{v.x, v.y, v.z, 0.0f};
  const XrQuaternionf r = multiply(multiply(q, p), conjugate(q));
  return {r.x, r.y, r.z};
}

inline XrVector3f add(const XrVector3f& a, const XrVector3f& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline XrVector3f sub(const XrVector3f& a, const XrVector3f& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline XrVector3f cross(const XrVector3f& a, const XrVector3f& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// a_from_c = a_from_b * b_from_c
inline XrPosef compose(const XrPosef& a_from_b, const XrPosef& b_from_c) {
  const XrVector3f t = rotate(a_from_b.orientation, b_from_c.position);
  return {multiply(a_from_b.orientation, b_from_c.orientation),
          {a_from_b.position.x + t.x, a_from_b.position.y + t.y, a_from_b.position.z + t.z}};
}

// b_from_a from a_from_b
inline XrPosef invert(const XrPosef& a_from_b) {
  const XrQuaternionf q = conjugate(a_from_b.orientation);
  const XrVector3f t = rotate(q, a_from_b.position);
  return {q, {-t.x, -t.y, -t.z}};
}

inline constexpr XrPosef identity_pose{{0.0f, 0.0f, 0.0f, 1.0f}, {0.0f, 0.0f, 0.0f}};

// Spec §2.17: an orientation must be a unit quaternion (within a small tolerance).
inline bool is_unit(const XrQuaternionf& q) {
  const float norm = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  return std::fabs(norm - 1.0f) < 1e-3f;
}

}  // namespace mesen::simxr
