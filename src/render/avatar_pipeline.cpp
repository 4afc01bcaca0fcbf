// Layouts and pipeline variants for avatars (avatar_pipeline.hpp).
#include "avatar_pipeline.hpp"

#include "gpu_avatar.hpp"
#include "graphics_pipeline.hpp"
#include "pipeline_layouts.hpp"

#include "mesen/render/offscreen_target.hpp"
#include "mesen/render/vk_check.hpp"
#include "shader_code.hpp"
#include "shadow_map.hpp"

#include <cstddef>
#include <vector>

namespace mesen::render {

AvatarPipeline::AvatarPipeline(Device& device, int shadow_kernel_radius)
    : device_(device), shadow_kernel_radius_(shadow_kernel_radius) {
  const VkDevice d = device.device();
  vertex_ = make_shader_module(d, avatar_vert_spirv(), "vkCreateShaderModule (avatar.vert)");
  mtoon_ = make_shader_module(d, mtoon_frag_spirv(), "vkCreateShaderModule (mtoon.frag)");
  pbr_ = make_shader_module(d, pbr_frag_spirv(), "vkCreateShaderModule (pbr.frag)");
  caster_ = make_shader_module(d, caster_frag_spirv(), "vkCreateShaderModule (caster.frag)");

  skin_ = make_shader_module(d, skin_comp_spirv(), "vkCreateShaderModule (skin.comp)");
  const VkShaderStageFlags both = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
  const VkShaderStageFlags compute = VK_SHADER_STAGE_COMPUTE_BIT;
  frame_set_layout_ = make_set_layout(d,
                                      {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
                                       {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, compute, nullptr},
                                       {2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, compute, nullptr},
                                       {3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, both, nullptr},
                                       {4, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 1, both, nullptr},
                                       {5, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
                                        VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
                                       {6, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, compute, nullptr}},
                                      "vkCreateDescriptorSetLayout (avatar frame)");
  avatar_set_layout_ = make_set_layout(d, {{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, compute, nullptr}},
                                       "vkCreateDescriptorSetLayout (avatar morph deltas)");
  primitive_set_layout_ = make_set_layout(d, {{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, compute, nullptr}},
                                          "vkCreateDescriptorSetLayout (primitive streams)");
  std::vector<VkDescriptorSetLayoutBinding> textures;
  for (uint32_t b = 0; b < material_texture_count; ++b)
    textures.push_back({b, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr});
  material_set_layout_ = make_set_layout(d, textures, "vkCreateDescriptorSetLayout (avatar material)");

  const VkDescriptorSetLayout sets[3] = {frame_set_layout_.get(), avatar_set_layout_.get(),
                                         material_set_layout_.get()};
  const VkPushConstantRange push{both, 0, sizeof(AvatarDrawConstants)};
  layout_ = make_pipeline_layout(d, sets, {&push, 1}, "vkCreatePipelineLayout (avatars)");

  const VkDescriptorSetLayout skin_sets[3] = {frame_set_layout_.get(), avatar_set_layout_.get(),
                                              primitive_set_layout_.get()};
  const VkPushConstantRange skin_push{compute, 0, sizeof(SkinJobConstants)};
  skin_layout_ = make_pipeline_layout(d, skin_sets, {&skin_push, 1}, "vkCreatePipelineLayout (skinning)");
  VkComputePipelineCreateInfo skin_info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  skin_info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  skin_info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  skin_info.stage.module = skin_.get();
  skin_info.stage.pName = "main";
  skin_info.layout = skin_layout_.get();
  VkPipeline skin = VK_NULL_HANDLE;
  vk_check(vkCreateComputePipelines(d, VK_NULL_HANDLE, 1, &skin_info, nullptr, &skin), "vkCreateComputePipelines (skin.comp)");
  skin_pipeline_ = UniquePipeline(d, skin);
}

VkPipeline AvatarPipeline::pipeline(VkSampleCountFlagBits samples, AvatarShading shading, bool blend,
                                    uint32_t view_mask, uint32_t features) {
  const auto key = std::make_tuple(samples, shading, blend, view_mask, features);
  if (auto it = pipelines_.find(key); it != pipelines_.end()) return it->second.get();
  return pipelines_.emplace(key, make(samples, shading, blend, view_mask, features, Pass::colour)).first->second.get();
}

VkPipeline AvatarPipeline::depth_pipeline(VkSampleCountFlagBits samples, uint32_t view_mask) {
  const auto key = std::make_pair(samples, view_mask);
  if (auto it = depth_pipelines_.find(key); it != depth_pipelines_.end()) return it->second.get();
  return depth_pipelines_.emplace(key, make(samples, AvatarShading::pbr, false, view_mask, 0, Pass::depth_prepass))
      .first->second.get();
}

VkPipeline AvatarPipeline::shadow_pipeline(bool masked) {
  UniquePipeline& p = masked ? masked_shadow_ : shadow_;
  if (!p) p = make(VK_SAMPLE_COUNT_1_BIT, AvatarShading::pbr, false, 0, 0, masked ? Pass::masked_shadow : Pass::shadow);
  return p.get();
}

UniquePipeline AvatarPipeline::make(VkSampleCountFlagBits samples, AvatarShading shading, bool blend,
                                    uint32_t view_mask, uint32_t features, Pass pass) {
  // The shadow passes draw into the shadow map alone; the depth pre-pass into a view's target,
  // its colour attachment present (dynamic rendering's formats must match) but not written.
  const bool depth_only = pass == Pass::shadow || pass == Pass::masked_shadow;
  const bool prepass = pass == Pass::depth_prepass;

  // Constant 0: the outline pass (avatar.vert, mtoon.frag); 1: the shadow taps (light.glsl);
  // 2: the material's features (material_features.glsl). A shader without one ignores it.
  struct {
    VkBool32 outline;
    int32_t shadow_kernel_radius;
    uint32_t features;
  } constants{shading == AvatarShading::outline ? VK_TRUE : VK_FALSE, shadow_kernel_radius_, features};
  const VkSpecializationMapEntry entries[3] = {{0, 0, sizeof(VkBool32)},
                                               {1, sizeof(VkBool32), sizeof(int32_t)},
                                               {2, sizeof(VkBool32) + sizeof(int32_t), sizeof(uint32_t)}};
  const VkSpecializationInfo specialization{3, entries, sizeof constants, &constants};
  VkPipelineShaderStageCreateInfo stages[2] = {{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO},
                                               {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO}};
  stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
  stages[0].module = vertex_.get();
  stages[0].pName = "main";
  stages[0].pSpecializationInfo = &specialization;
  stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
  stages[1].module = pass == Pass::masked_shadow ? caster_.get() : shading == AvatarShading::pbr ? pbr_.get() : mtoon_.get();
  stages[1].pName = "main";
  stages[1].pSpecializationInfo = &specialization;

  // Binding 0: the frame's skinned vertices (skin.comp: position, normal, tangent in the world);
  // 1, 2, 3: the primitive's own TEXCOORD_0, colours, TEXCOORD_1 (upload_avatar's streams).
  const VkVertexInputBindingDescription bindings[4] = {{0, sizeof(SkinnedVertex), VK_VERTEX_INPUT_RATE_VERTEX},
                                                       {1, sizeof(float) * 2, VK_VERTEX_INPUT_RATE_VERTEX},
                                                       {2, sizeof(float) * 4, VK_VERTEX_INPUT_RATE_VERTEX},
                                                       {3, sizeof(float) * 2, VK_VERTEX_INPUT_RATE_VERTEX}};
  const VkVertexInputAttributeDescription attributes[6] = {
      {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(SkinnedVertex, position_world)},
      {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(SkinnedVertex, normal_world)},
      {2, 1, VK_FORMAT_R32G32_SFLOAT, 0},
      {3, 2, VK_FORMAT_R32G32B32A32_SFLOAT, 0},
      {4, 3, VK_FORMAT_R32G32_SFLOAT, 0},
      {5, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(SkinnedVertex, tangent_world)}};
  GraphicsPipelineDesc desc;
  desc.stages = {stages, pass == Pass::shadow || prepass ? 1u : 2u};  // opaque casters, depth: no fragment shader
  desc.bindings = bindings;
  desc.attributes = attributes;
  desc.layout = layout_.get();
  desc.samples = samples;
  desc.view_mask = view_mask;
  desc.shadow_map = depth_only;
  desc.colour_writes = !prepass;
  desc.blend = blend;
  // LESS_OR_EQUAL: an outline hull coinciding with its surface at silhouettes stays behind it,
  // and the set's colour passes where its depth pre-pass left the same depth.
  desc.depth_compare = VK_COMPARE_OP_LESS_OR_EQUAL;
  desc.dynamic_cull_and_depth_write = true;
  return make_graphics_pipeline(device_.device(), desc, "avatars");
}

}  // namespace mesen::render
