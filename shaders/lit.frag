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

vec3 surface_n;

vec3 surface_response(vec3 to_light, vec3 arriving, float visibility) {
  return arriving * (max(dot(surface_n, to_light), 0.0) * visibility);
}

void main() {
  surface_n = normalize(normal_world);
  vec3 arriving_total;
  const vec3 irradiance = light.ambient.rgb + sum_lights(position_world, every_punctual_light(),
                                                         caster_visibility(position_world, surface_n), arriving_total);
  color = vec4(albedo.rgb * irradiance, albedo.a);
}
