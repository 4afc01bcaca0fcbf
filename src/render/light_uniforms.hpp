// shaders/light.glsl's uniform block (set 0, binding 0) on the CPU, std140, and how a scene's
// lights fill it. Pure CPU (unit tested).
#pragma once

#include "mesen/render/scene.hpp"
#include "shadow_fit.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <span>

namespace mesen::render {

struct PunctualLightUniforms {
  glm::vec4 position_range;  // xyz world, w range (m; 0 unlimited)
  glm::vec4 beam_spot;       // xyz the beam, w 1 = spot
  glm::vec4 color;           // rgb at 1 m
  glm::vec4 cone;            // x cos(outer), y 1 / (cos(inner) − cos(outer))
};

// Binding 1 is the pass's views (view_slots.hpp, a dynamic uniform buffer), binding 2 (lit.frag)
// or 5 (the avatar shaders) the shadow map.
struct LightUniforms {
  glm::vec4 direction_world;
  glm::vec4 color;
  glm::vec4 ambient;
  glm::mat4 texture_from_world;  // shadow_fit.hpp
  // x normal offset (m; a spot's at 1 m from it), y one texel in texture units, z 1 = on,
  // w which light casts: 0 the directional light, i + 1 punctual light i (a spot)
  glm::vec4 shadow;
  glm::uvec4 punctual_count;     // x
  PunctualLightUniforms punctual[max_punctual_lights];
};

// Which light casts the scene's shadows, if any. Throws std::invalid_argument for two shadowing
// lights or a shadowing point light.
struct ShadowCaster {
  enum class Kind { none, directional, spot } kind = Kind::none;
  size_t spot = 0;  // into the punctual lights, for Kind::spot
};
ShadowCaster shadow_caster(const DirectionalLight& light, std::span<const PunctualLight> punctual);

// `shadow` is the caster's projection (any, without one). Throws std::invalid_argument naming the light ("punctual light 3: …") for more than
// max_punctual_lights, a position or colour that is not finite, a negative range, a beam that is
// not a direction, or cones outside 0 ≤ inner < outer ≤ π/2.
LightUniforms light_uniforms(const DirectionalLight& light, std::span<const PunctualLight> punctual,
                             const ShadowCaster& caster, const ShadowProjection& shadow, uint32_t shadow_map_px);

}  // namespace mesen::render
