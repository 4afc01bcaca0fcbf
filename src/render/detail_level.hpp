// Which level of an avatar's primitive a pass draws: its coarser level (GpuPrimitive's coarse
// indices, avatar/simplify.hpp) where that level's error, seen through each of the pass's views
// at its target's size, comes to at most a given number of pixels anywhere in the draw's bounds;
// else the full one. On a CPU rasteriser an avatar's triangles, not its pixels, are most of its
// cost wherever it is small on screen (docs/decisions.md).
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <span>

#include "gpu_avatar.hpp"
#include "shadow_fit.hpp"

namespace mesen::render {

struct DetailChoice {
  std::span<const glm::mat4> clip_from_world;  // the pass's views (or the shadow map's light)
  glm::vec2 target_px{0.0f};
  float max_error_px = 0.0f;  // 0: always the full level
  uint64_t* coarse_draws = nullptr;  // counts the draws at the coarse level, where given
};

// The most pixels a metre spans anywhere in the box (at its corner nearest the eye), seen through
// clip_from_world on a target_px image; infinite where a corner is at or behind the eye.
float pixels_per_metre(const WorldBounds& bounds_world, const glm::mat4& clip_from_world, glm::vec2 target_px);

// Whether the pass draws prim, within bounds_world, at its coarse level.
bool draws_coarse(const GpuPrimitive& prim, const WorldBounds& bounds_world, const DetailChoice& choice);

}  // namespace mesen::render
