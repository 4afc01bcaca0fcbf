// Set geometry. Faces are wound counter-clockwise seen from outside; hard edges get their own
// vertices so flat faces shade flat.
#include "set_geometry.hpp"

#include <cmath>
#include <numbers>
#include <tuple>

namespace mesen::assets {
namespace {

void add_quad(Primitive& prim, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {
  // a, b, c, d counter-clockwise seen from the side the normal points to.
  const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
  const auto base = static_cast<std::uint32_t>(prim.positions_m.size());
  for (const glm::vec3& p : {a, b, c, d}) {
    prim.positions_m.push_back(p);
    prim.normals.push_back(n);
  }
  prim.indices.insert(prim.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
}

glm::vec3 yawed(glm::vec3 v, float yaw_rad) {
  const float c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  return {c * v.x + s * v.z, v.y, -s * v.x + c * v.z};
}

}  // namespace

void add_box(Primitive& prim, glm::vec3 center_m, glm::vec3 half_m, float yaw_rad) {
  auto p = [&](float sx, float sy, float sz) { return center_m + yawed(half_m * glm::vec3(sx, sy, sz), yaw_rad); };
  add_quad(prim, p(-1, -1, 1), p(1, -1, 1), p(1, 1, 1), p(-1, 1, 1));      // +z
  add_quad(prim, p(1, -1, -1), p(-1, -1, -1), p(-1, 1, -1), p(1, 1, -1));  // −z
  add_quad(prim, p(1, -1, 1), p(1, -1, -1), p(1, 1, -1), p(1, 1, 1));      // +x
  add_quad(prim, p(-1, -1, -1), p(-1, -1, 1), p(-1, 1, 1), p(-1, 1, -1));  // −x
  add_quad(prim, p(-1, 1, 1), p(1, 1, 1), p(1, 1, -1), p(-1, 1, -1));      // +y
  add_quad(prim, p(-1, -1, -1), p(1, -1, -1), p(1, -1, 1), p(-1, -1, 1));  // −y
}

void add_cylinder(Primitive& prim, glm::vec3 base_center_m, float radius_m, float height_m, int segments) {
  const glm::vec3 up{0.0F, height_m, 0.0F};
  auto rim = [&](int k) {
    const float a = 2.0F * std::numbers::pi_v<float> * static_cast<float>(k) / static_cast<float>(segments);
    return glm::vec3(std::sin(a), 0.0F, std::cos(a));
  };
  for (int k = 0; k < segments; ++k) {
    // Side: smooth normals round the cylinder.
    const glm::vec3 d0 = rim(k), d1 = rim(k + 1);
    const auto base = static_cast<std::uint32_t>(prim.positions_m.size());
    for (const auto& [p, n] : {std::pair{base_center_m + radius_m * d0, d0}, std::pair{base_center_m + radius_m * d1, d1},
                               std::pair{base_center_m + radius_m * d1 + up, d1}, std::pair{base_center_m + radius_m * d0 + up, d0}}) {
      prim.positions_m.push_back(p);
      prim.normals.push_back(n);
    }
    prim.indices.insert(prim.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  for (const bool top : {true, false}) {
    const glm::vec3 c = base_center_m + (top ? up : glm::vec3(0.0F));
    const glm::vec3 n{0.0F, top ? 1.0F : -1.0F, 0.0F};
    const auto base = static_cast<std::uint32_t>(prim.positions_m.size());
    prim.positions_m.push_back(c);
    prim.normals.push_back(n);
    for (int k = 0; k < segments; ++k) {
      prim.positions_m.push_back(c + radius_m * rim(k));
      prim.normals.push_back(n);
    }
    for (int k = 0; k < segments; ++k) {
      const std::uint32_t a = base + 1 + static_cast<std::uint32_t>(k);
      const std::uint32_t b = base + 1 + static_cast<std::uint32_t>((k + 1) % segments);
      if (top)
        prim.indices.insert(prim.indices.end(), {base, a, b});
      else
        prim.indices.insert(prim.indices.end(), {base, b, a});
    }
  }
}

void add_arc_wall(Primitive& prim, glm::vec3 center_m, float radius_m, float a0_rad, float a1_rad, float y0_m, float y1_m,
                  float thickness_m, int segments) {
  auto at = [&](float a, float r, float y) { return center_m + glm::vec3(r * std::sin(a), y, r * std::cos(a)); };
  for (int k = 0; k < segments; ++k) {
    const float a = a0_rad + (a1_rad - a0_rad) * static_cast<float>(k) / static_cast<float>(segments);
    const float b = a0_rad + (a1_rad - a0_rad) * static_cast<float>(k + 1) / static_cast<float>(segments);
    const float ri = radius_m, ro = radius_m + thickness_m;
    // Inner face (toward the centre), with normals pointing inward round the curve.
    const auto base = static_cast<std::uint32_t>(prim.positions_m.size());
    const glm::vec3 na = -glm::vec3(std::sin(a), 0.0F, std::cos(a)), nb = -glm::vec3(std::sin(b), 0.0F, std::cos(b));
    for (const auto& [p, n] : {std::pair{at(a, ri, y0_m), na}, std::pair{at(b, ri, y0_m), nb}, std::pair{at(b, ri, y1_m), nb},
                               std::pair{at(a, ri, y1_m), na}}) {
      prim.positions_m.push_back(p);
      prim.normals.push_back(n);
    }
    const bool ccw = glm::dot(glm::cross(at(b, ri, y0_m) - at(a, ri, y0_m), at(b, ri, y1_m) - at(a, ri, y0_m)), na) > 0.0F;
    if (ccw)
      prim.indices.insert(prim.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    else
      prim.indices.insert(prim.indices.end(), {base, base + 2, base + 1, base, base + 3, base + 2});
    // Top edge, and the outer face for a wall seen from behind.
    add_quad(prim, at(a, ri, y1_m), at(b, ri, y1_m), at(b, ro, y1_m), at(a, ro, y1_m));
    if (glm::dot(prim.normals.back(), glm::vec3(0.0F, 1.0F, 0.0F)) < 0.0F) {
      prim.positions_m.resize(prim.positions_m.size() - 4);
      prim.normals.resize(prim.normals.size() - 4);
      prim.indices.resize(prim.indices.size() - 6);
      add_quad(prim, at(a, ro, y1_m), at(b, ro, y1_m), at(b, ri, y1_m), at(a, ri, y1_m));
    }
  }
}

}  // namespace mesen::assets
