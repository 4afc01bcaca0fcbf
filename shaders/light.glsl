// The directional light, up to 8 point and spot lights, and the one shadow map (mirrored by
// src/render/light_uniforms.hpp): set 0 binding 0, and the map at SHADOW_BINDING, which the
// including shader defines. The map belongs to the directional light or to one of the spots
// (shadow.w); the other lights cast nothing.
//
// One loop for every shader (sum_lights): the including shader defines surface_response, what
// its surface sends toward the eye for one light, and sum_lights adds that up over the
// directional light and the draw's own punctual lights (those whose cone and range reach it,
// culled on the CPU: src/render/light_cull.hpp). The shadowing light's visibility is looked up
// once per fragment, before the loop: llvmpipe runs both sides of every branch, so a lookup
// inside the loop cost it once per light whichever light cast the shadow.

#define MAX_PUNCTUAL_LIGHTS 8
struct PunctualLight {
  vec4 position_range;  // xyz world, w range (m; 0 unlimited)
  vec4 beam_spot;       // xyz the spot's beam (unit), w 1 = spot
  vec4 color;           // rgb: what a white Lambert surface facing it 1 m away shows
  vec4 cone;            // x cos(outer cone), y 1 / (cos(inner) − cos(outer))
};

layout(set = 0, binding = 0) uniform Light {
  vec4 direction_world;     // the way the light travels, unit length
  vec4 color;               // linear RGB
  vec4 ambient;             // linear RGB
  mat4 texture_from_world;  // the shadow map: x, y in 0..1 across it, z the depth compared
  vec4 shadow;              // x: normal offset (m; a spot's at 1 m), y: one texel in texture units,
                            // z: 1 = shadows on, w: 0 the directional light's, i + 1 spot i's
  uvec4 punctual_count;     // x
  PunctualLight punctual[MAX_PUNCTUAL_LIGHTS];
} light;

layout(set = 0, binding = SHADOW_BINDING) uniform sampler2DShadow shadow_map;

// The quality level's shadow filter (src/render/quality.hpp): 1 takes 3×3 taps one texel apart,
// 0 a single tap; each tap is a bilinear 2×2 comparison.
layout(constant_id = 1) const int shadow_kernel_radius = 1;

// The shadowing light's visibility at a point: normal_world unit length, facing the side being
// shaded; to_light the unit direction toward the light; offset_scale 1 for the directional
// light, the distance for a spot (its texels grow with it). The point is moved off the surface
// along its normal by a texel or two before the lookup ("normal offset"), more where the light
// grazes it, so a lit surface does not shadow itself between texel centres (acne); the shadow
// pass adds a slope-scaled depth bias for the same reason. The taps soften the edge over about
// three texels.
float shadow_visibility(vec3 position_world, vec3 normal_world, vec3 to_light, float offset_scale) {
  const float grazing = 1.0 - abs(dot(normal_world, to_light));
  const vec3 p = position_world + normal_world * light.shadow.x * offset_scale * (0.5 + grazing);
  const vec4 h = light.texture_from_world * vec4(p, 1.0);
  if (h.w <= 0.0) return 1.0;  // behind a spot: its cone does not reach there anyway
  const vec3 s = h.xyz / h.w;  // w is 1 for the directional light's orthographic map
  if (s.z >= 1.0) return 1.0;  // beyond the fitted depth range: nothing there casts
  float lit = 0.0;
  for (int dy = -shadow_kernel_radius; dy <= shadow_kernel_radius; ++dy)
    for (int dx = -shadow_kernel_radius; dx <= shadow_kernel_radius; ++dx)
      lit += texture(shadow_map, vec3(s.xy + vec2(dx, dy) * light.shadow.y, s.z));
  const int side = 2 * shadow_kernel_radius + 1;
  return lit / float(side * side);
}

// The unit direction from a point toward punctual light i, and the square of its distance.
vec3 toward_punctual(uint i, vec3 position_world, out float distance2) {
  const vec3 d = light.punctual[i].position_range.xyz - position_world;
  distance2 = max(dot(d, d), 1e-4);
  return d * inversesqrt(distance2);
}

// Light i at a point: its colour there (to_light from toward_punctual). The inverse square law
// with KHR_lights_punctual's range window clamp(1 − (d/range)⁴, 0, 1)² and its spot falloff t²,
// t = clamp((cos θ − cos outer) / (cos inner − cos outer), 0, 1).
vec3 punctual_arriving(uint i, vec3 to_light, float distance2) {
  float attenuation = 1.0 / distance2;
  const float range_m = light.punctual[i].position_range.w;
  if (range_m > 0.0) {
    const float r2 = distance2 / (range_m * range_m);
    const float window = clamp(1.0 - r2 * r2, 0.0, 1.0);
    attenuation *= window * window;
  }
  if (light.punctual[i].beam_spot.w > 0.5) {
    const float cos_theta = dot(-to_light, light.punctual[i].beam_spot.xyz);
    const float t = clamp((cos_theta - light.punctual[i].cone.x) * light.punctual[i].cone.y, 0.0, 1.0);
    attenuation *= t * t;
  }
  return light.punctual[i].color.rgb * attenuation;
}

// The shadowing light's visibility at a point (1 where no light casts shadows), once per
// fragment; normal_world as shadow_visibility's.
float caster_visibility(vec3 position_world, vec3 normal_world) {
  if (light.shadow.z < 0.5) return 1.0;
  if (light.shadow.w < 0.5) return shadow_visibility(position_world, normal_world, -light.direction_world.xyz, 1.0);
  const uint i = uint(light.shadow.w + 0.5) - 1u;
  float distance2;
  const vec3 to_light = toward_punctual(i, position_world, distance2);
  return shadow_visibility(position_world, normal_world, to_light, sqrt(distance2));
}

// What the surface sends toward the eye for one light arriving from to_light with this colour
// (before its shadow), visibility 0…1 its shadow: defined by the including shader.
vec3 surface_response(vec3 to_light, vec3 arriving, float visibility);

// The draw's lights: light_count indices into light.punctual, 4 bits each in light_list (the
// first in the low bits); a caller that does not cull passes every light.
struct LightList {
  uint count;
  uint packed;
};
LightList every_punctual_light() { return LightList(light.punctual_count.x, 0x76543210u); }

// surface_response summed over the directional light and the listed punctual lights, with the
// shadowing light's visibility (`visibility`, from caster_visibility, or 1). arriving_total: the
// colours that arrived, summed (MToon's rim).
vec3 sum_lights(vec3 position_world, LightList lights, float visibility, out vec3 arriving_total) {
  const bool directional_shadowed = light.shadow.z > 0.5 && light.shadow.w < 0.5;
  vec3 sum = surface_response(-light.direction_world.xyz, light.color.rgb, directional_shadowed ? visibility : 1.0);
  arriving_total = light.color.rgb;
  const uint shadowing = light.shadow.z > 0.5 ? uint(light.shadow.w + 0.5) : 0u;
  for (uint k = 0; k < lights.count; ++k) {
    const uint i = (lights.packed >> (4u * k)) & 0xFu;
    float distance2;
    const vec3 to_light = toward_punctual(i, position_world, distance2);
    const vec3 arriving = punctual_arriving(i, to_light, distance2);
    if (arriving == vec3(0.0)) continue;  // outside its cone or range, where the CPU could not tell
    sum += surface_response(to_light, arriving, shadowing == i + 1u ? visibility : 1.0);
    arriving_total += arriving;
  }
  return sum;
}
