#version 450
#extension GL_GOOGLE_include_directive : require
// Every vertex of one primitive of one posed avatar, once per prepared frame: its active morph
// targets, then linear blend skinning with four joints (glTF 2.0 §3.7.3.3), into the frame's
// skinned-vertex buffer in the world's frame. Every pass and view of the frame (the shadow map,
// the depth pre-pass, colour, outlines, each eye, each preview) then reads the result instead
// of skinning again (issue 10: skinning once per avatar per prepared frame).

layout(local_size_x = 64) in;

// The frame's joint matrices and active morphs (set 0, as avatar_interface.glsl has them).
layout(std430, set = 0, binding = 1) readonly buffer Joints { mat4 world_from_bind[]; };
struct ActiveMorph {
  uint target;
  float weight;
};
layout(std430, set = 0, binding = 2) readonly buffer Morphs { ActiveMorph active_morphs[]; };
struct SkinnedVertex {
  vec4 position_world;  // w 1
  vec4 normal_world;    // w 0
  vec4 tangent_world;   // w the handedness
};
layout(std430, set = 0, binding = 6) writeonly buffer Skinned { SkinnedVertex skinned[]; };
// The avatar's morph deltas: per primitive, per target, per vertex, position then normal.
layout(std430, set = 1, binding = 0) readonly buffer Deltas { vec4 morph_deltas[]; };
// The primitive's vertex buffer as 32-bit words: its streams at the word offsets below
// (src/render/gpu_avatar.hpp's layout: positions and normals vec3, tangents and weights vec4,
// joints four 16-bit indices).
layout(std430, set = 2, binding = 0) readonly buffer Streams { uint words[]; };

layout(push_constant) uniform Job {
  uint joint_base;
  uint morph_base;
  uint vertex_count;
  uint active_base;
  uint active_count;
  uint output_base;  // the primitive's first vertex in `skinned`
  uint positions_word, normals_word, tangents_word, joints_word, weights_word;
} job;

vec3 read_vec3(uint word) { return vec3(uintBitsToFloat(words[word]), uintBitsToFloat(words[word + 1]), uintBitsToFloat(words[word + 2])); }
vec4 read_vec4(uint word) { return vec4(read_vec3(word), uintBitsToFloat(words[word + 3])); }

void main() {
  const uint v = gl_GlobalInvocationID.x;
  if (v >= job.vertex_count) return;
  // `precise`: the same positions, bit for bit, however the compiler would fuse the arithmetic.
  precise vec3 p = read_vec3(job.positions_word + 3 * v);
  vec3 n = read_vec3(job.normals_word + 3 * v);
  for (uint i = 0; i < job.active_count; ++i) {
    const ActiveMorph m = active_morphs[job.active_base + i];
    const uint at = job.morph_base + 2 * (m.target * job.vertex_count + v);
    p += m.weight * morph_deltas[at].xyz;
    n += m.weight * morph_deltas[at + 1].xyz;
  }
  const uint packed0 = words[job.joints_word + 2 * v], packed1 = words[job.joints_word + 2 * v + 1];
  const uvec4 joints = uvec4(packed0 & 0xFFFFu, packed0 >> 16, packed1 & 0xFFFFu, packed1 >> 16);
  const vec4 weights = read_vec4(job.weights_word + 4 * v);
  precise const mat4 world_from_mesh = weights.x * world_from_bind[job.joint_base + joints.x] +
                                       weights.y * world_from_bind[job.joint_base + joints.y] +
                                       weights.z * world_from_bind[job.joint_base + joints.z] +
                                       weights.w * world_from_bind[job.joint_base + joints.w];
  precise const vec3 position_world = (world_from_mesh * vec4(p, 1.0)).xyz;
  const vec4 tangent_mesh = read_vec4(job.tangents_word + 4 * v);
  // The 3×3 part stands in for its inverse transpose: joints carry rotation and uniform scale.
  skinned[job.output_base + v].position_world = vec4(position_world, 1.0);
  skinned[job.output_base + v].normal_world = vec4(normalize(mat3(world_from_mesh) * n), 0.0);
  skinned[job.output_base + v].tangent_world = vec4(normalize(mat3(world_from_mesh) * tangent_mesh.xyz), tangent_mesh.w);
}
