// Shadow projections fitted to the scene (shadow_fit.hpp).
#include "shadow_fit.hpp"

#include "mesen/render/view.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace mesen::render {
namespace {

// Clip x, y in −1..1 → texture 0..1 (row 0 at clip y = −1, the framebuffer's top as rasterised).
glm::mat4 texture_from_clip() {
  glm::mat4 m(1.0f);
  m[0][0] = 0.5f;
  m[1][1] = 0.5f;
  m[3][0] = 0.5f;
  m[3][1] = 0.5f;
  return m;
}

// Any up not along the light will do; +Y unless the light goes (nearly) straight up or down.
glm::vec3 up_for(const glm::vec3& travel) {
  return std::abs(travel.y) > 0.99f ? glm::vec3(0.0f, 0.0f, 1.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
}

}  // namespace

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
  for (int i = 0; i < 8; ++i) add(glm::vec3(world_from_object * glm::vec4(b.corner(i), 1.0f)));
}

ShadowProjection fit_shadow(const glm::vec3& light_travel_world, const WorldBounds& bounds, uint32_t map_size_px) {
  WorldBounds b = bounds;
  if (b.empty()) {
    b.add(glm::vec3(-0.5f));
    b.add(glm::vec3(0.5f));
  }
  const glm::vec3 travel = glm::normalize(light_travel_world);
  const glm::vec3 centre = 0.5f * (b.min_m + b.max_m);
  // The light's frame looks down its −Z along the light, from the centre (depth is fitted below).
  const glm::mat4 light_from_world = glm::lookAtRH(centre, centre + travel, up_for(travel));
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
  s.texture_from_world = texture_from_clip() * s.clip_from_world;
  s.texel_m = std::max(hi.x - lo.x, hi.y - lo.y) / float(map_size_px);
  return s;
}

ShadowProjection fit_spot_shadow(const glm::vec3& position_world, const glm::vec3& beam_world, float outer_cone_rad,
                                 const WorldBounds& bounds, uint32_t map_size_px) {
  const glm::vec3 beam = glm::normalize(beam_world);
  const glm::mat4 light_from_world = glm::lookAtRH(position_world, position_world + beam, up_for(beam));
  float far_m = spot_shadow_near_m + 1.0f;
  if (!bounds.empty()) {
    WorldBounds in_light;
    in_light.add_transformed(light_from_world, bounds);
    far_m = std::max(far_m, -in_light.min_m.z * 1.01f);  // it looks down −Z: the most negative z is the farthest
  }
  const float half_angle_rad = std::min(outer_cone_rad, spot_shadow_max_half_angle_rad);
  const Fov fov{-half_angle_rad, half_angle_rad, half_angle_rad, -half_angle_rad};
  ShadowProjection s;
  s.clip_from_world = clip_from_view(fov, spot_shadow_near_m, far_m) * light_from_world;
  s.texture_from_world = texture_from_clip() * s.clip_from_world;
  s.texel_m = 2.0f * std::tan(half_angle_rad) / float(map_size_px);
  s.perspective = true;
  return s;
}

}  // namespace mesen::render
