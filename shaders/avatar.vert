#version 450
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// Avatars, from their vertices as skin.comp left them this frame (morphed and skinned into the
// world, once for every pass and view): into the pass's view. As the outline pass (constant
// `outline`) the surface is pushed out along its normal: MToon's inverted hull
// (VRMC_materials_mtoon 1.0, "Outline"), in metres in the world or as a share of the screen height.

#include "avatar_interface.glsl"

layout(constant_id = 0) const bool outline = false;

layout(location = 0) in vec3 skinned_position_world;
layout(location = 1) in vec3 skinned_normal_world;
layout(location = 2) in vec2 uv0_mesh;
layout(location = 3) in vec4 color_linear;
layout(location = 4) in vec2 uv1_mesh;
layout(location = 5) in vec4 skinned_tangent_world;  // xyz, w the handedness (glTF)

layout(location = 0) out vec3 position_world;
layout(location = 1) out vec3 normal_world;
layout(location = 2) out vec2 uv0;
layout(location = 3) out vec4 vertex_color;
layout(location = 4) out vec2 uv1;
layout(location = 5) out vec4 tangent_world;

void main() {
  position_world = skinned_position_world;
  normal_world = skinned_normal_world;
  tangent_world = skinned_tangent_world;
  uv0 = uv0_mesh;
  uv1 = uv1_mesh;
  vertex_color = color_linear;

  const Material material = materials[draw.material];
  if (outline && material.outline_width.y == 1.0) position_world += normal_world * material.outline_width.x;
  // `precise`: the depth pre-pass and the colour pass are two pipelines, and without it a
  // compiler may fuse multiply-adds differently in each, so the colour pass's LESS_OR_EQUAL
  // against the pre-pass's depth could fail by a rounding. (The `invariant` qualifier would say
  // the same, but glslang puts it on gl_PerVertex's member, which Mesa warns of.)
  precise const vec4 clip = views.clip_from_world[gl_ViewIndex] * vec4(position_world, 1.0);
  gl_Position = clip;
  if (outline && material.outline_width.y == 2.0) {
    // Screen mode: the width is a share of the screen height, so offset in NDC (× w to undo
    // the divide), x scaled by height/width to keep the width the same in pixels both ways.
    vec2 dir = (views.clip_from_world[gl_ViewIndex] * vec4(normal_world, 0.0)).xy;
    if (dot(dir, dir) > 1e-12) {
      dir = normalize(dir);
      dir.x *= views.viewport_px.y / views.viewport_px.x;
      gl_Position.xy += dir * material.outline_width.x * 2.0 * gl_Position.w;
    }
  }
}
