#version 450
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// Avatars: morph targets (only the active ones), then linear blend skinning with four joints
// (glTF 2.0 §3.7.3.3), all on the GPU. As the outline pass (constant `outline`) the skinned
// surface is pushed out along its normal: MToon's inverted hull (VRMC_materials_mtoon 1.0,
// "Outline"), in metres in the world or as a share of the screen height.

#include "avatar_interface.glsl"

layout(constant_id = 0) const bool outline = false;

layout(location = 0) in vec3 position_mesh;  // bind pose, the mesh's frame
layout(location = 1) in vec3 normal_mesh;
layout(location = 2) in vec2 uv0_mesh;
layout(location = 3) in vec4 color_linear;
layout(location = 4) in uvec4 joints;
layout(location = 5) in vec4 weights;
layout(location = 6) in vec2 uv1_mesh;
layout(location = 7) in vec4 tangent_mesh;  // xyz, w the handedness (glTF)

layout(location = 0) out vec3 position_world;
layout(location = 1) out vec3 normal_world;
layout(location = 2) out vec2 uv0;
layout(location = 3) out vec4 vertex_color;
layout(location = 4) out vec2 uv1;
layout(location = 5) out vec4 tangent_world;

void main() {
  // `precise` on everything the position comes from: the depth pre-pass and the colour pass are
  // two pipelines, and without it a compiler may fuse multiply-adds differently in each, so the
  // colour pass's LESS_OR_EQUAL against the pre-pass's depth could fail by a rounding. (The
  // `invariant` qualifier would say the same, but glslang puts it on gl_PerVertex's member,
  // which Mesa warns of.)
  precise vec3 p = position_mesh;
  vec3 n = normal_mesh;
  for (uint i = 0; i < draw.active_count; ++i) {
    const ActiveMorph m = active_morphs[draw.active_base + i];
    const uint at = draw.morph_base + 2 * (m.target * draw.vertex_count + uint(gl_VertexIndex));
    p += m.weight * morph_deltas[at].xyz;
    n += m.weight * morph_deltas[at + 1].xyz;
  }
  precise const mat4 world_from_mesh = weights.x * world_from_bind[draw.joint_base + joints.x] +
                                       weights.y * world_from_bind[draw.joint_base + joints.y] +
                                       weights.z * world_from_bind[draw.joint_base + joints.z] +
                                       weights.w * world_from_bind[draw.joint_base + joints.w];
  precise const vec3 skinned_world = (world_from_mesh * vec4(p, 1.0)).xyz;
  position_world = skinned_world;
  // The 3×3 part stands in for its inverse transpose: joints carry rotation and uniform scale.
  normal_world = normalize(mat3(world_from_mesh) * n);
  tangent_world = vec4(normalize(mat3(world_from_mesh) * tangent_mesh.xyz), tangent_mesh.w);
  uv0 = uv0_mesh;
  uv1 = uv1_mesh;
  vertex_color = color_linear;

  const Material material = materials[draw.material];
  if (outline && material.outline_width.y == 1.0) position_world += normal_world * material.outline_width.x;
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
