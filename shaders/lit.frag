#version 450
#extension GL_GOOGLE_include_directive : require
// One directional light: Lambert's cosine law, times the light's visibility from the shadow
// map, plus a constant ambient term, in linear colour (the sRGB target encodes on write).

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
  color = vec4(albedo.rgb * (light.ambient.rgb + light.color.rgb * lambert * visibility), albedo.a);
}
