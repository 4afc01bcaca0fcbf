// The one directional light and its shadow map (mirrored by src/render/mesh_pipeline.hpp's
// LightUniforms): set 0 binding 0, and the map at SHADOW_BINDING, which the including shader
// defines. light_visibility gives 1 where the light reaches a point and 0 where a caster hides it.

layout(set = 0, binding = 0) uniform Light {
  vec4 direction_world;     // the way the light travels, unit length
  vec4 color;               // linear RGB
  vec4 ambient;             // linear RGB
  mat4 texture_from_world;  // the shadow map: x, y in 0..1 across it, z the depth compared
  vec4 shadow;              // x: normal offset (m), y: one texel in texture units, z: 1 = shadows on
} light;

layout(set = 0, binding = SHADOW_BINDING) uniform sampler2DShadow shadow_map;

// normal_world: unit length, facing the side being shaded. The point is moved off the surface
// along its normal by a texel or two before the lookup ("normal offset"), more where the light
// grazes it, so a lit surface does not shadow itself between texel centres (acne); the shadow
// pass adds a slope-scaled depth bias for the same reason. 3×3 taps one texel apart, each a
// bilinear 2×2 comparison, soften the edge over about three texels.
float light_visibility(vec3 position_world, vec3 normal_world) {
  if (light.shadow.z < 0.5) return 1.0;
  const float grazing = 1.0 - abs(dot(normal_world, -light.direction_world.xyz));
  const vec3 p = position_world + normal_world * light.shadow.x * (0.5 + grazing);
  const vec3 s = (light.texture_from_world * vec4(p, 1.0)).xyz;
  if (s.z >= 1.0) return 1.0;  // beyond the fitted depth range: nothing there casts
  float lit = 0.0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) lit += texture(shadow_map, vec3(s.xy + vec2(dx, dy) * light.shadow.y, s.z));
  return lit / 9.0;
}
