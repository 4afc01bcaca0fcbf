#version 450
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// Rigid meshes: object → world with one matrix per draw, world → clip from the pass's view
// block (one eye per view index); normals to the world for lighting. The push constants fit in
// 128 bytes, the least every Vulkan device offers.

#define VIEWS_BINDING 1
#include "views.glsl"

layout(location = 0) in vec3 position_object;
layout(location = 1) in vec3 normal_object;
layout(location = 2) in vec4 color_linear;

layout(push_constant) uniform Draw {
  mat4 world_from_object;
  mat3 world_from_object_normals;  // inverse transpose of world_from_object's 3×3
  vec4 base_color;
} draw;

layout(location = 0) out vec3 normal_world;
layout(location = 1) out vec4 albedo;
layout(location = 2) out vec3 position_world;

void main() {
  position_world = (draw.world_from_object * vec4(position_object, 1.0)).xyz;
  gl_Position = views.clip_from_world[gl_ViewIndex] * vec4(position_world, 1.0);
  normal_world = draw.world_from_object_normals * normal_object;
  albedo = color_linear * draw.base_color;
}
