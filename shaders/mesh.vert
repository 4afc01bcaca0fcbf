#version 450
// Rigid meshes: object → clip with one matrix per draw; normals to the world for lighting.
// The push constants fit in 128 bytes, the least every Vulkan device offers.

layout(location = 0) in vec3 position_object;
layout(location = 1) in vec3 normal_object;
layout(location = 2) in vec4 color_linear;

layout(push_constant) uniform Draw {
  mat4 clip_from_object;
  mat3 world_from_object_normals;  // inverse transpose of world_from_object's 3×3
  vec4 base_color;
} draw;

layout(location = 0) out vec3 normal_world;
layout(location = 1) out vec4 albedo;

void main() {
  gl_Position = draw.clip_from_object * vec4(position_object, 1.0);
  normal_world = draw.world_from_object_normals * normal_object;
  albedo = color_linear * draw.base_color;
}
