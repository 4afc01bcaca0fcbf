// The directional light, up to 8 point and spot lights, and the one shadow map (mirrored by
// src/render/light_uniforms.hpp): set 0 binding 0, and the map at SHADOW_BINDING, which the
// including shader defines. The map belongs to the directional light or to one of the spots
// (shadow.w); the other lights cast nothing. light_visibility gives 1 where the directional
// light reaches a point and 0 where a caster hides it; punctual_light gives what light i brings
// there before its shadow and punctual_visibility that shadow.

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

// The shadowing light's visibility at a point: normal_world unit length, facing the side being
// shaded; to_light the unit direction toward the light; offset_scale 1 for the directional
// light, the distance for a spot (its texels grow with it). The point is moved off the surface
// along its normal by a texel or two before the lookup ("normal offset"), more where the light
// grazes it, so a lit surface does not shadow itself between texel centres (acne); the shadow
// pass adds a slope-scaled depth bias for the same reason. 3×3 taps one texel apart, each a
// bilinear 2×2 comparison, soften the edge over about three texels.
float shadow_visibility(vec3 position_world, vec3 normal_world, vec3 to_light, float offset_scale) {
  const float grazing = 1.0 - abs(dot(normal_world, to_light));
  const vec3 p = position_world + normal_world * light.shadow.x * offset_scale * (0.5 + grazing);
  const vec4 h = light.texture_from_world * vec4(p, 1.0);
  if (h.w <= 0.0) return 1.0;  // behind a spot: its cone does not reach there anyway
  const vec3 s = h.xyz / h.w;  // w is 1 for the directional light's orthographic map
  if (s.z >= 1.0) return 1.0;  // beyond the fitted depth range: nothing there casts
  float lit = 0.0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) lit += texture(shadow_map, vec3(s.xy + vec2(dx, dy) * light.shadow.y, s.z));
  return lit / 9.0;
}

float light_visibility(vec3 position_world, vec3 normal_world) {
  if (light.shadow.z < 0.5 || light.shadow.w > 0.5) return 1.0;
  return shadow_visibility(position_world, normal_world, -light.direction_world.xyz, 1.0);
}

// Light i at a point: its colour there, and to_light the unit direction toward it. The inverse
// square law with KHR_lights_punctual's range window clamp(1 − (d/range)⁴, 0, 1)² and its spot
// falloff t², t = clamp((cos θ − cos outer) / (cos inner − cos outer), 0, 1). Its shadow is
// apart (punctual_visibility), so MToon can take it through its ramp as it takes the
// directional light's.
vec3 punctual_light(uint i, vec3 position_world, out vec3 to_light) {
  const vec3 d = light.punctual[i].position_range.xyz - position_world;
  const float distance2 = max(dot(d, d), 1e-4);
  to_light = d * inversesqrt(distance2);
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

// 1 where light i reaches the point, 0 where a caster hides it; 1 for every light but the one
// that casts the shadows (normal_world and to_light as shadow_visibility's).
float punctual_visibility(uint i, vec3 position_world, vec3 normal_world, vec3 to_light) {
  if (light.shadow.z < 0.5 || uint(light.shadow.w + 0.5) != i + 1u) return 1.0;
  return shadow_visibility(position_world, normal_world, to_light,
                           distance(light.punctual[i].position_range.xyz, position_world));
}
