#version 450
#extension GL_GOOGLE_include_directive : require
// Lambert's cosine law for the directional light, times its visibility from the shadow map, and
// for each punctual light, plus a constant ambient term, in linear colour (the sRGB target
// encodes on write).

#define SHADOW_BINDING 2
#include "light.glsl"

layout(location = 0) in vec3 normal_world;
layout(location = 1) in vec4 albedo;
layout(location = 2) in vec3 position_world;

layout(location = 0) out vec4 color;

void main() {
  const vec3 n = normalize(normal_world);
  const float lambert = max(dot(n, -light.direction_world.xyz), 0.0);
  const float visibility = lambert > 0.0 ? light_visibility(position_world, n) : 0.0;
  vec3 irradiance = light.ambient.rgb + light.color.rgb * lambert * visibility;
  for (uint i = 0; i < light.punctual_count.x; ++i) {
    vec3 to_light;
    const vec3 arriving = punctual_light(i, position_world, to_light);
    const float lambert_i = max(dot(n, to_light), 0.0);
    if (arriving == vec3(0.0) || lambert_i == 0.0) continue;
    irradiance += arriving * lambert_i * punctual_visibility(i, position_world, n, to_light);
  }
  color = vec4(albedo.rgb * irradiance, albedo.a);
}
