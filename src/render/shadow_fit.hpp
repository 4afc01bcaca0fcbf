// Where the shadow map looks from: an orthographic projection along the directional light,
// fitted round the scene's bounds so every caster and receiver is inside it, or a perspective
// one from a spot light, covering its cone out to the farthest point of the bounds. Pure CPU (unit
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
  // Corner c (0 … 7): bit 0 picks max x, bit 1 max y, bit 2 max z.
  glm::vec3 corner(int c) const {
    return {(c & 1) ? max_m.x : min_m.x, (c & 2) ? max_m.y : min_m.y, (c & 4) ? max_m.z : min_m.z};
  }
};

struct ShadowProjection {
  glm::mat4 clip_from_world{1.0f};     // the shadow pass: Vulkan clip space (y flipped as clip_from_view)
  glm::mat4 texture_from_world{1.0f};  // the lookup: x, y in 0..1 across the map, z its depth 0..1
  // The world size of one texel (the larger of its two sides); for a spot, at 1 m from the light
  // (it grows with the distance).
  float texel_m = 0.0f;
  bool perspective = false;  // a spot's: texture_from_world's w must be divided by
};

// light_travel_world: the way the light travels (need not be unit length). An empty bounds
// gives a projection of a 1 m box round the origin.
ShadowProjection fit_shadow(const glm::vec3& light_travel_world, const WorldBounds& bounds, uint32_t map_size_px);

// Nothing nearer a spot than this casts its shadow: a spot usually sits inside its own housing.
inline constexpr float spot_shadow_near_m = 0.25f;
// The map covers the cone, up to 80° off the beam (a wider cone is shadowed within 80° only).
inline constexpr float spot_shadow_max_half_angle_rad = 1.3962634f;

// From position_world down beam_world (need not be unit length): depth 0 at spot_shadow_near_m,
// 1 at the bounds' farthest corner along the beam.
ShadowProjection fit_spot_shadow(const glm::vec3& position_world, const glm::vec3& beam_world, float outer_cone_rad,
                                 const WorldBounds& bounds, uint32_t map_size_px);

}  // namespace mesen::render
