// Where the shadow map looks from: an orthographic projection along the directional light,
// fitted round the scene's bounds so every caster and receiver is inside it. Pure CPU (unit
// tested): the numbers go to the shadow pass (clip_from_world) and to the shaders
// (texture_from_world, to look the map up).
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <cstdint>

namespace mesen::render {

// An axis-aligned box in the world; empty until it takes a point.
struct WorldBounds {
  glm::vec3 min_m{1e30f};
  glm::vec3 max_m{-1e30f};

  bool empty() const { return min_m.x > max_m.x; }
  void add(const glm::vec3& p_m);
  void add(const WorldBounds& other);
  // The eight corners of object_bounds carried by world_from_object.
  void add_transformed(const glm::mat4& world_from_object, const WorldBounds& object_bounds);
};

struct ShadowProjection {
  glm::mat4 clip_from_world{1.0f};     // the shadow pass: Vulkan clip space (y flipped as clip_from_view)
  glm::mat4 texture_from_world{1.0f};  // the lookup: x, y in 0..1 across the map, z its depth 0..1
  float texel_m = 0.0f;                // the world size of one texel (the larger of its two sides)
};

// light_travel_world: the way the light travels (need not be unit length). An empty bounds
// gives a projection of a 1 m box round the origin.
ShadowProjection fit_shadow(const glm::vec3& light_travel_world, const WorldBounds& bounds, uint32_t map_size_px);

}  // namespace mesen::render
