#version 450
// One directional light: Lambert's cosine law plus a constant ambient term, in linear colour
// (the sRGB target encodes on write).

layout(set = 0, binding = 0) uniform Light {
  vec4 direction_world;  // the way the light travels, unit length
  vec4 color;            // linear RGB
  vec4 ambient;          // linear RGB
} light;

layout(location = 0) in vec3 normal_world;
layout(location = 1) in vec4 albedo;
layout(location = 2) in vec3 position_world;

layout(location = 0) out vec4 color;

void main() {
  const vec3 n = normalize(normal_world);
  const float lambert = max(dot(n, -light.direction_world.xyz), 0.0);
  color = vec4(albedo.rgb * (light.ambient.rgb + light.color.rgb * lambert), albedo.a);
}
