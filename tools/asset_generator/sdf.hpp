// Signed distance functions for the characters' shapes (negative inside, metres) and the smooth
// blends between them. Only +, −, ×, ÷ and sqrt: those are exactly rounded in IEEE 754, so the
// meshes come out bit-identical on every x86-64 machine (libm's sin/exp are not).
// Formulas after Inigo Quilez, "distance functions" and "smooth minimum" (iquilezles.org).
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace mesen::assets::sdf {

inline float sphere(glm::vec3 p, glm::vec3 center_m, float radius_m) { return glm::length(p - center_m) - radius_m; }

// A capsule whose radius goes linearly from radius_a_m at a to radius_b_m at b. Exact only
// for equal radii; close enough for the gentle tapers of limbs (the mesher only needs the sign
// and a gradient that points outwards).
inline float round_cone(glm::vec3 p, glm::vec3 a, glm::vec3 b, float radius_a_m, float radius_b_m) {
  const glm::vec3 ab = b - a;
  const float t = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0F, 1.0F);
  return glm::length(p - (a + t * ab)) - (radius_a_m + t * (radius_b_m - radius_a_m));
}

// Axis-aligned ellipsoid, iq's bound: k0·(k0−1)/k1 with k0 = |p/r|, k1 = |p/r²|.
inline float ellipsoid(glm::vec3 p, glm::vec3 center_m, glm::vec3 radii_m) {
  const glm::vec3 q = p - center_m;
  const float k0 = glm::length(q / radii_m);
  const float k1 = glm::length(q / (radii_m * radii_m));
  if (k1 == 0.0F) return -std::min(radii_m.x, std::min(radii_m.y, radii_m.z));
  return k0 * (k0 - 1.0F) / k1;
}

// Axis-aligned box with rounded edges; half_m is the half size before rounding.
inline float round_box(glm::vec3 p, glm::vec3 center_m, glm::vec3 half_m, float round_m) {
  const glm::vec3 q = glm::abs(p - center_m) - half_m + round_m;
  return glm::length(glm::max(q, 0.0F)) + std::min(std::max(q.x, std::max(q.y, q.z)), 0.0F) - round_m;
}

// Polynomial smooth minimum (iq, "smooth minimum", quadratic): blends within k_m of the seam.
inline float smooth_union(float a, float b, float k_m) {
  if (k_m <= 0.0F) return std::min(a, b);
  const float h = std::max(k_m - std::abs(a - b), 0.0F) / k_m;
  return std::min(a, b) - h * h * k_m * 0.25F;
}

inline float smooth_subtract(float from, float cut, float k_m) { return -smooth_union(-from, cut, k_m); }

}  // namespace mesen::assets::sdf
