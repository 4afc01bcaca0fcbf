// The graphics pipelines that draw avatars (shaders/avatar.vert with mtoon.frag or pbr.frag),
// their descriptor set layouts and the CPU mirrors of shaders/avatar_interface.glsl.
// Variants: sample count × shading (PBR, MToon, MToon outline) × blending × view mask (mono or
// multiview stereo) × material features (which textures it reads, alpha mask, unlit); cull mode and depth
// writes are dynamic state (core in Vulkan 1.3), so double-sided and z-writing transparent
// materials need no variants of their own.
#pragma once

#include "mesen/render/device.hpp"
#include "mesen/render/handles.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <map>
#include <tuple>

namespace mesen::render {

// avatar_interface.glsl's push constants.
struct AvatarDrawConstants {
  uint32_t material = 0;
  uint32_t light_count = 0;  // light_cull.hpp's DrawLights
  uint32_t light_list = 0;
};
static_assert(sizeof(AvatarDrawConstants) == 12, "push constants must fit the 128 bytes every device has");

// avatar_interface.glsl's Material (std430: eight vec4s).
struct GpuMaterial {
  glm::vec4 base_color{1.0f};
  glm::vec4 shade_color{0.0f};
  glm::vec4 emissive{0.0f};
  glm::vec4 rim{0.0f};            // rgb colour, a fresnel power
  glm::vec4 outline{0.0f};        // rgb colour, a lighting mix
  glm::vec4 shading{0.0f};        // shift, toony, rim lift, rim lighting mix
  glm::vec4 surface{0.0f};        // metallic, roughness, alpha cutoff (< 0: none), unlit
  glm::vec4 outline_width{0.0f};  // width, mode (0 none, 1 world, 2 screen), 1 = blended
  // Per texture slot (base colour, shade multiply, metallic-roughness, emissive, normal), two
  // rows of its KHR_texture_transform: (a, b, offset u, uv set), (c, d, offset v, 0).
  glm::vec4 uv_rows[10] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {1, 0, 0, 0}, {0, 1, 0, 0}, {1, 0, 0, 0},
                           {0, 1, 0, 0}, {1, 0, 0, 0}, {0, 1, 0, 0}, {1, 0, 0, 0}, {0, 1, 0, 0}};
  glm::vec4 normal_map{0.0f};  // x: normalTexture.scale, y: 1 = the material has a normal map
};
static_assert(sizeof(GpuMaterial) == 304);

struct ActiveMorph {
  uint32_t target = 0;
  float weight = 0.0f;
};

// shaders/skin.comp's push constants: one primitive of one posed avatar.
struct SkinJobConstants {
  uint32_t joint_base = 0;
  uint32_t morph_base = 0;
  uint32_t vertex_count = 0;
  uint32_t active_base = 0;
  uint32_t active_count = 0;
  uint32_t output_base = 0;  // its first vertex in the frame's skinned-vertex buffer
  uint32_t positions_word = 0, normals_word = 0, tangents_word = 0, joints_word = 0, weights_word = 0;
};
static_assert(sizeof(SkinJobConstants) == 44);

// skin.comp's output, what avatar.vert reads as its binding 0 (std430).
struct SkinnedVertex {
  glm::vec4 position_world;
  glm::vec4 normal_world;
  glm::vec4 tangent_world;
};
static_assert(sizeof(SkinnedVertex) == 48);

enum class AvatarShading { pbr, mtoon, outline };

// shaders/material_features.glsl's bits: what a material's pipeline variant reads and does.
enum MaterialFeature : uint32_t {
  base_color_texture = 1u << 0,
  shade_multiply_texture = 1u << 1,
  metallic_roughness_texture = 1u << 2,
  emissive_texture = 1u << 3,
  normal_texture = 1u << 4,
  alpha_masked = 1u << 5,
  unlit = 1u << 6,
};

// Set 0 (per frame): 0 light uniforms, 1 joint matrices, 2 active morphs, 3 materials, 4 the
// pass's views (dynamic uniform buffer, view_slots.hpp), 5 the shadow map, 6 the skinned
// vertices (skin.comp writes them).
// Set 1 (per avatar): 0 morph deltas. Set 2 (per material): 0 base colour, 1 shade multiply,
// 2 metallic-roughness, 3 emissive, 4 normal textures; for skin.comp, set 2 is instead the
// primitive's vertex buffer (primitive_set_layout).
class AvatarPipeline {
 public:
  static constexpr uint32_t material_texture_count = 5;  // base, shade multiply, metallic-roughness, emissive, normal

  // shadow_kernel_radius: the quality level's (quality.hpp), for every colour variant.
  AvatarPipeline(Device& device, int shadow_kernel_radius);

  // Made on first use; `features` are the material's MaterialFeature bits.
  VkPipeline pipeline(VkSampleCountFlagBits samples, AvatarShading shading, bool blend, uint32_t view_mask,
                      uint32_t features);
  // Depth only into ShadowMap's format, from the frame's skinned vertices as the views, with a
  // slope-scaled bias; cull mode per draw (back faces only for one-sided materials). `masked`:
  // with shaders/caster.frag, so alphaMode MASK texels under the cutoff cast nothing.
  VkPipeline shadow_pipeline(bool masked = false);
  // Depth only into a view's target (its colour untouched): the pre-pass of the fixed draws, so
  // that what they hide of each other is never shaded. Made on first use.
  VkPipeline depth_pipeline(VkSampleCountFlagBits samples, uint32_t view_mask);
  VkPipelineLayout layout() const { return layout_.get(); }
  VkDescriptorSetLayout frame_set_layout() const { return frame_set_layout_.get(); }
  VkDescriptorSetLayout avatar_set_layout() const { return avatar_set_layout_.get(); }
  VkDescriptorSetLayout material_set_layout() const { return material_set_layout_.get(); }
  VkDescriptorSetLayout primitive_set_layout() const { return primitive_set_layout_.get(); }
  // skin.comp: sets 0 and 1 as above, set 2 the primitive's streams.
  VkPipeline skin_pipeline() const { return skin_pipeline_.get(); }
  VkPipelineLayout skin_layout() const { return skin_layout_.get(); }

 private:
  Device& device_;
  UniqueShaderModule vertex_;
  UniqueShaderModule mtoon_;
  UniqueShaderModule pbr_;
  UniqueDescriptorSetLayout frame_set_layout_;
  UniqueDescriptorSetLayout avatar_set_layout_;
  UniqueDescriptorSetLayout material_set_layout_;
  UniqueDescriptorSetLayout primitive_set_layout_;
  UniquePipelineLayout layout_;
  UniqueShaderModule skin_;
  UniquePipelineLayout skin_layout_;
  UniquePipeline skin_pipeline_;
  int shadow_kernel_radius_;
  std::map<std::tuple<VkSampleCountFlagBits, AvatarShading, bool, uint32_t, uint32_t>, UniquePipeline> pipelines_;
  std::map<std::pair<VkSampleCountFlagBits, uint32_t>, UniquePipeline> depth_pipelines_;
  UniqueShaderModule caster_;
  UniquePipeline shadow_, masked_shadow_;

  enum class Pass { colour, shadow, masked_shadow, depth_prepass };
  UniquePipeline make(VkSampleCountFlagBits samples, AvatarShading shading, bool blend, uint32_t view_mask,
                      uint32_t features, Pass pass);
};

}  // namespace mesen::render
