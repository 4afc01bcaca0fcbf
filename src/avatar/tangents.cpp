#include "mesen/avatar/tangents.hpp"

#include <cmath>

#include <glm/geometric.hpp>

namespace mesen::avatar {
namespace {

// Any unit vector perpendicular to n.
glm::vec3 perpendicular(const glm::vec3& n) {
  const glm::vec3 other = std::abs(n.x) < 0.9f ? glm::vec3(1.0f, 0.0f, 0.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
  return glm::normalize(glm::cross(other, n));
}

}  // namespace

std::vector<glm::vec4> vertex_tangents(const Primitive& p, int uv_set) {
  const size_t n = p.positions_m.size();
  if (p.tangents.size() == n) return p.tangents;
  const std::vector<glm::vec2>& uv = uv_set == 1 && p.uv1.size() == n ? p.uv1 : p.uv0;
  std::vector<glm::vec3> t_sum(n, glm::vec3(0.0f)), b_sum(n, glm::vec3(0.0f));
  if (uv.size() == n && p.mode == PrimitiveMode::triangles) {
    const size_t corners = p.indices.empty() ? n : p.indices.size();
    const auto index = [&](size_t c) { return p.indices.empty() ? c : static_cast<size_t>(p.indices[c]); };
    for (size_t c = 0; c + 2 < corners; c += 3) {
      const size_t i0 = index(c), i1 = index(c + 1), i2 = index(c + 2);
      if (i0 >= n || i1 >= n || i2 >= n) continue;
      const glm::vec3 e1 = p.positions_m[i1] - p.positions_m[i0], e2 = p.positions_m[i2] - p.positions_m[i0];
      const glm::vec2 d1 = uv[i1] - uv[i0], d2 = uv[i2] - uv[i0];
      const float det = d1.x * d2.y - d2.x * d1.y;
      if (std::abs(det) < 1e-12f) continue;  // no UV area: no gradient
      // dP/du and dP/dv, weighted by the triangle's UV area (bigger triangles say more).
      const glm::vec3 t = (e1 * d2.y - e2 * d1.y) * std::copysign(1.0f, det);
      const glm::vec3 b = (e2 * d1.x - e1 * d2.x) * std::copysign(1.0f, det);
      for (const size_t i : {i0, i1, i2}) {
        t_sum[i] += t;
        b_sum[i] += b;
      }
    }
  }
  std::vector<glm::vec4> out(n);
  for (size_t i = 0; i < n; ++i) {
    const glm::vec3 normal = p.normals.size() == n && glm::length(p.normals[i]) > 0.0f ? glm::normalize(p.normals[i])
                                                                                      : glm::vec3(0.0f, 0.0f, 1.0f);
    glm::vec3 t = t_sum[i] - normal * glm::dot(normal, t_sum[i]);  // Gram-Schmidt
    if (glm::length(t) < 1e-9f) {
      out[i] = glm::vec4(perpendicular(normal), 1.0f);
      continue;
    }
    t = glm::normalize(t);
    // glTF's UVs start at the image's top, and its normal maps are green-up (toward the image's
    // top): the bitangent cross(N, T)·w must run against increasing v.
    const float w = glm::dot(glm::cross(normal, t), b_sum[i]) > 0.0f ? -1.0f : 1.0f;
    out[i] = glm::vec4(t, w);
  }
  return out;
}

}  // namespace mesen::avatar
