#include "light_uniforms.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

namespace mesen::render {
namespace {

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

PunctualLightUniforms punctual_uniforms(const PunctualLight& l, size_t index) {
  const std::string name = "punctual light " + std::to_string(index);
  if (!finite(l.position_world)) throw std::invalid_argument(name + ": its position is not finite");
  if (!finite(l.color_at_1m) || l.color_at_1m.r < 0.0f || l.color_at_1m.g < 0.0f || l.color_at_1m.b < 0.0f)
    throw std::invalid_argument(name + ": its colour must be finite and not negative");
  if (!(l.range_m >= 0.0f) || !std::isfinite(l.range_m))
    throw std::invalid_argument(name + ": range " + std::to_string(l.range_m) + " m, expected 0 (unlimited) or more");
  PunctualLightUniforms u{};
  u.position_range = glm::vec4(l.position_world, l.range_m);
  u.color = glm::vec4(l.color_at_1m, 0.0f);
  if (!l.spot) return u;
  const float beam_length = glm::length(l.beam_world);
  if (!std::isfinite(beam_length) || beam_length < 1e-6f) throw std::invalid_argument(name + ": a spot whose beam is not a direction");
  if (!(l.inner_cone_rad >= 0.0f && l.inner_cone_rad < l.outer_cone_rad && l.outer_cone_rad <= glm::half_pi<float>()))
    throw std::invalid_argument(name + ": cones " + std::to_string(l.inner_cone_rad) + " and " + std::to_string(l.outer_cone_rad) +
                                " rad, expected 0 ≤ inner < outer ≤ π/2");
  u.beam_spot = glm::vec4(l.beam_world / beam_length, 1.0f);
  // KHR_lights_punctual's spot falloff: (cos θ − cos outer) / (cos inner − cos outer), clamped.
  const float cos_outer = std::cos(l.outer_cone_rad);
  u.cone = glm::vec4(cos_outer, 1.0f / std::max(std::cos(l.inner_cone_rad) - cos_outer, 1e-4f), 0.0f, 0.0f);
  return u;
}

}  // namespace

ShadowCaster shadow_caster(const DirectionalLight& light, std::span<const PunctualLight> punctual) {
  ShadowCaster caster;
  if (light.casts_shadows) caster.kind = ShadowCaster::Kind::directional;
  for (size_t i = 0; i < punctual.size(); ++i) {
    if (!punctual[i].casts_shadows) continue;
    const std::string name = "punctual light " + std::to_string(i);
    if (!punctual[i].spot)
      throw std::invalid_argument(name + ": a point light cannot cast shadows (only the directional light or a spot can)");
    if (caster.kind == ShadowCaster::Kind::directional)
      throw std::invalid_argument(name + " and the directional light both cast shadows: the renderer has one shadow map");
    if (caster.kind == ShadowCaster::Kind::spot)
      throw std::invalid_argument(name + " and punctual light " + std::to_string(caster.spot) +
                                  " both cast shadows: the renderer has one shadow map");
    caster = {ShadowCaster::Kind::spot, i};
  }
  return caster;
}

LightUniforms light_uniforms(const DirectionalLight& light, std::span<const PunctualLight> punctual,
                             const ShadowCaster& caster, const ShadowProjection& shadow, uint32_t shadow_map_px) {
  if (punctual.size() > max_punctual_lights)
    throw std::invalid_argument("the scene has " + std::to_string(punctual.size()) + " punctual lights, at most " +
                                std::to_string(max_punctual_lights));
  LightUniforms u{};
  u.direction_world = glm::vec4(light.direction_world, 0.0f);
  u.color = glm::vec4(light.color, 0.0f);
  u.ambient = glm::vec4(light.ambient, 0.0f);
  u.texture_from_world = shadow.texture_from_world;
  // A texel and a half of normal offset (light.glsl) keeps a lit face clear of its own samples.
  u.shadow = glm::vec4(1.5f * shadow.texel_m, 1.0f / float(shadow_map_px), caster.kind == ShadowCaster::Kind::none ? 0.0f : 1.0f,
                       caster.kind == ShadowCaster::Kind::spot ? float(caster.spot + 1) : 0.0f);
  u.punctual_count = glm::uvec4(static_cast<uint32_t>(punctual.size()), 0u, 0u, 0u);
  for (size_t i = 0; i < punctual.size(); ++i) u.punctual[i] = punctual_uniforms(punctual[i], i);
  return u;
}

}  // namespace mesen::render
