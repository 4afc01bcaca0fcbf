// Orthographic shadow projection fitted to the scene (shadow_fit.hpp).
#include "shadow_fit.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace mesen::render {

void WorldBounds::add(const glm::vec3& p_m) {
  min_m = glm::min(min_m, p_m);
  max_m = glm::max(max_m, p_m);
}

void WorldBounds::add(const WorldBounds& other) {
  if (other.empty()) return;
  add(other.min_m);
  add(other.max_m);
}

void WorldBounds::add_transformed(const glm::mat4& world_from_object, const WorldBounds& b) {
  if (b.empty()) return;
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 corner((i & 1) ? b.max_m.x : b.min_m.x, (i & 2) ? b.max_m.y : b.min_m.y,
                           (i & 4) ? b.max_m.z : b.min_m.z);
    add(glm::vec3(world_from_object * glm::vec4(corner, 1.0f)));
  }
}

ShadowProjection fit_shadow(const glm::vec3& light_travel_world, const WorldBounds& bounds, uint32_t map_size_px) {
  WorldBounds b = bounds;
  if (b.empty()) {
    b.add(glm::vec3(-0.5f));
    b.add(glm::vec3(0.5f));
  }
  const glm::vec3 travel = glm::normalize(light_travel_world);
  const glm::vec3 centre = 0.5f * (b.min_m + b.max_m);
  // Any up not along the light will do; +Y unless the light comes (nearly) straight down.
  const glm::vec3 up = std::abs(travel.y) > 0.99f ? glm::vec3(0.0f, 0.0f, 1.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
  // The light's frame looks down its −Z along the light, from the centre (depth is fitted below).
  const glm::mat4 light_from_world = glm::lookAtRH(centre, centre + travel, up);
  WorldBounds in_light;
  in_light.add_transformed(light_from_world, b);
  // A margin so geometry on the bounds' faces is not clipped by rounding.
  const glm::vec3 margin = 0.01f * (in_light.max_m - in_light.min_m) + glm::vec3(1e-3f);
  const glm::vec3 lo = in_light.min_m - margin;
  const glm::vec3 hi = in_light.max_m + margin;
  // x, y → −1..1 (y flipped, so glTF's counter-clockwise fronts stay so, as clip_from_view);
  // depth: nearest to the light (largest z: it looks down −Z) → 0, farthest → 1.
  glm::mat4 clip_from_light(1.0f);
  clip_from_light[0][0] = 2.0f / (hi.x - lo.x);
  clip_from_light[3][0] = -(hi.x + lo.x) / (hi.x - lo.x);
  clip_from_light[1][1] = -2.0f / (hi.y - lo.y);
  clip_from_light[3][1] = (hi.y + lo.y) / (hi.y - lo.y);
  clip_from_light[2][2] = -1.0f / (hi.z - lo.z);
  clip_from_light[3][2] = hi.z / (hi.z - lo.z);
  ShadowProjection s;
  s.clip_from_world = clip_from_light * light_from_world;
  // Clip x, y in −1..1 → texture 0..1 (row 0 at clip y = −1, the framebuffer's top as rasterised).
  glm::mat4 texture_from_clip(1.0f);
  texture_from_clip[0][0] = 0.5f;
  texture_from_clip[1][1] = 0.5f;
  texture_from_clip[3][0] = 0.5f;
  texture_from_clip[3][1] = 0.5f;
  s.texture_from_world = texture_from_clip * s.clip_from_world;
  s.texel_m = std::max(hi.x - lo.x, hi.y - lo.y) / float(map_size_px);
  return s;
}

}  // namespace mesen::render
