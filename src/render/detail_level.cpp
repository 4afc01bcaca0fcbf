// The level of detail a pass draws (detail_level.hpp).
#include "detail_level.hpp"

#include <algorithm>
#include <limits>

namespace mesen::render {

float pixels_per_metre(const WorldBounds& bounds_world, const glm::mat4& clip_from_world, glm::vec2 target_px) {
  constexpr float infinite = std::numeric_limits<float>::infinity();
  if (bounds_world.empty()) return infinite;
  const glm::mat4 m = glm::transpose(clip_from_world);  // m[i]: clip coordinate i's row
  float most = 0.0f;
  for (int c = 0; c < 8; ++c) {
    const glm::vec4 h = clip_from_world * glm::vec4(bounds_world.corner(c), 1.0f);
    if (!(h.w > 1e-4f)) return infinite;
    // d(x/w)/dp = (row x − (x/w) row w) / w, in normalised device units per metre; a pixel is
    // 2 / size of them.
    const glm::vec3 dx = (glm::vec3(m[0]) - (h.x / h.w) * glm::vec3(m[3])) / h.w;
    const glm::vec3 dy = (glm::vec3(m[1]) - (h.y / h.w) * glm::vec3(m[3])) / h.w;
    most = std::max({most, 0.5f * target_px.x * glm::length(dx), 0.5f * target_px.y * glm::length(dy)});
  }
  return most;
}

bool draws_coarse(const GpuPrimitive& prim, const WorldBounds& bounds_world, const DetailChoice& choice) {
  if (prim.coarse_index_count == 0 || !(choice.max_error_px > 0.0f)) return false;
  for (const glm::mat4& clip : choice.clip_from_world)
    if (coarse_level_error_m * pixels_per_metre(bounds_world, clip, choice.target_px) > choice.max_error_px) return false;
  return true;
}

}  // namespace mesen::render
