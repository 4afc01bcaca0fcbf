// An AvatarModel in GPU memory: vertex streams and indices per primitive, every primitive's
// morph deltas in one storage buffer, textures as sRGB or linear images with a sampler per glTF
// sampler, and the descriptor sets that bind them. The model itself is kept (without its
// images) for evaluating poses each frame.
#pragma once

#include "avatar_pipeline.hpp"
#include "shadow_fit.hpp"
#include "mesen/avatar/model.hpp"
#include "mesen/render/device.hpp"
#include "mesen/render/resources.hpp"

#include <vector>

namespace mesen::render {

// One primitive's streams in one buffer: positions | normals | uv0 | colours | joints | weights
// | uv1 | tangents | indices (offsets below; positions at 0). skin.comp reads the positions,
// normals, tangents, joints and weights as a storage buffer; avatar.vert the uv sets and colours
// as vertex streams.
struct GpuPrimitive {
  Buffer buffer;
  // Positions, normals, TEXCOORD_0, colours, joints, weights, TEXCOORD_1, tangents:
  // AvatarPipeline's bindings.
  static constexpr uint32_t stream_count = 8;
  VkDeviceSize offsets[stream_count] = {};  // per vertex stream, in AvatarPipeline's binding order
  VkDeviceSize indices_offset = 0;
  uint32_t vertex_count = 0;
  uint32_t index_count = 0;  // 0: not drawn (not triangles)
  // The coarser level (avatar/simplify.hpp) over the same vertices, after the indices in the
  // same buffer; 0 indices: none (not asked for, or nothing to gain).
  VkDeviceSize coarse_indices_offset = 0;
  uint32_t coarse_index_count = 0;
  uint32_t morph_base = 0;   // first vec4 of its deltas in GpuAvatar::morph_deltas
  uint32_t material = 0;     // into the avatar's materials; materials.size() is glTF's default
  WorldBounds bounds_mesh;   // round its bind-pose positions, in its mesh's frame
  bool morphed = false;      // has morph targets (its bounds then move)
  // Its buffer as skin.comp reads it (set 2 of the skinning layout), from the avatar's pool.
  VkDescriptorSet streams_set = VK_NULL_HANDLE;
};

struct GpuTexture {
  const Image* image = nullptr;  // into GpuAvatar::images, or the white image
  VkSampler sampler = VK_NULL_HANDLE;
};

struct GpuAvatar {
  avatar::AvatarModel model;  // images' pixels dropped once uploaded
  std::vector<std::vector<GpuPrimitive>> meshes;  // [mesh][primitive]
  std::vector<int> mesh_nodes;                    // nodes that show a mesh, in node order
  // [mesh_nodes index][primitive]: shown_first_person (seen by the wearer from inside its head,
  // avatar/first_person.hpp) and shown_third_person bits.
  static constexpr uint8_t shown_first_person = 1, shown_third_person = 2;
  std::vector<std::vector<uint8_t>> shown_by_mesh_node;
  Buffer morph_deltas;
  std::vector<Image> images;  // glTF images that materials use, as sRGB or linear views
  Image white;                // 1×1 white, for every texture a material does not have
  std::vector<UniqueSampler> samplers;  // per glTF texture, then one default
  UniqueDescriptorPool pool;
  VkDescriptorSet avatar_set = VK_NULL_HANDLE;
  std::vector<VkDescriptorSet> material_sets;  // per material, then glTF's default material
  // Per material, then glTF's default: its MaterialFeature bits (the textures really bound, not
  // the white stand-in; alpha mask; unlit), which pick its pipeline variant.
  std::vector<uint32_t> material_features;
};

// How far the coarser levels' surfaces may lie from the avatar's in the bind pose (simplify.hpp's
// limit; a bent joint can add as much again: 5.0 mm at most on the bundled avatars seated).
constexpr float coarse_level_error_m = 0.003f;

// Setup: throws (VulkanError, std::invalid_argument) naming the avatar and what is wrong.
// coarse_levels: also a coarser level of each primitive where one saves a tenth of its
// triangles or more (some milliseconds per avatar).
std::unique_ptr<GpuAvatar> upload_avatar(Device& device, const AvatarPipeline& pipeline,
                                         const avatar::AvatarModel& model, bool coarse_levels);

}  // namespace mesen::render
