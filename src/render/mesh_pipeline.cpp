// Pipeline state for lit meshes (mesh_pipeline.hpp).
#include "mesh_pipeline.hpp"

#include "graphics_pipeline.hpp"
#include "pipeline_layouts.hpp"

#include "mesen/render/offscreen_target.hpp"
#include "mesen/render/vk_check.hpp"
#include "shader_code.hpp"
#include "shadow_map.hpp"

namespace mesen::render {
MeshPipeline::MeshPipeline(Device& device, int shadow_kernel_radius)
    : device_(device), shadow_kernel_radius_(shadow_kernel_radius) {
  const VkDevice d = device.device();
  vertex_ = make_shader_module(d, mesh_vert_spirv(), "vkCreateShaderModule (mesh.vert)");
  fragment_ = make_shader_module(d, lit_frag_spirv(), "vkCreateShaderModule (lit.frag)");

  set_layout_ = make_set_layout(
      d,
      {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
       {1, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 1, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
       {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}},
      "vkCreateDescriptorSetLayout (light)");
  const VkDescriptorSetLayout set_layout = set_layout_.get();
  const VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(DrawConstants)};
  layout_ = make_pipeline_layout(d, {&set_layout, 1}, {&push, 1}, "vkCreatePipelineLayout (meshes)");
}

VkPipeline MeshPipeline::pipeline(VkSampleCountFlagBits samples, uint32_t view_mask) {
  const auto key = std::make_pair(samples, view_mask);
  if (auto it = pipelines_.find(key); it != pipelines_.end()) return it->second.get();
  return pipelines_.emplace(key, make(samples, view_mask, false)).first->second.get();
}

VkPipeline MeshPipeline::shadow_pipeline() {
  if (!shadow_) shadow_ = make(VK_SAMPLE_COUNT_1_BIT, 0, true);
  return shadow_.get();
}

UniquePipeline MeshPipeline::make(VkSampleCountFlagBits samples, uint32_t view_mask, bool depth_only) {

  VkPipelineShaderStageCreateInfo stages[2] = {{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO},
                                               {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO}};
  stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
  stages[0].module = vertex_.get();
  stages[0].pName = "main";
  stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
  stages[1].module = fragment_.get();
  stages[1].pName = "main";
  // Constant 1: the quality level's shadow taps (light.glsl).
  const int32_t kernel_radius = shadow_kernel_radius_;
  const VkSpecializationMapEntry entry{1, 0, sizeof(int32_t)};
  const VkSpecializationInfo specialization{1, &entry, sizeof kernel_radius, &kernel_radius};
  stages[1].pSpecializationInfo = &specialization;

  const VkVertexInputBindingDescription bindings[3] = {{0, sizeof(float) * 3, VK_VERTEX_INPUT_RATE_VERTEX},
                                                       {1, sizeof(float) * 3, VK_VERTEX_INPUT_RATE_VERTEX},
                                                       {2, sizeof(float) * 4, VK_VERTEX_INPUT_RATE_VERTEX}};
  const VkVertexInputAttributeDescription attributes[3] = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0},
                                                           {1, 1, VK_FORMAT_R32G32B32_SFLOAT, 0},
                                                           {2, 2, VK_FORMAT_R32G32B32A32_SFLOAT, 0}};
  GraphicsPipelineDesc desc;
  desc.stages = {stages, depth_only ? 1u : 2u};  // depth only: no fragment shader
  desc.bindings = bindings;
  desc.attributes = attributes;
  desc.layout = layout_.get();
  desc.samples = samples;
  desc.view_mask = view_mask;
  desc.shadow_map = depth_only;
  desc.cull = depth_only ? VK_CULL_MODE_FRONT_BIT : VK_CULL_MODE_BACK_BIT;  // shadow_pipeline(): see mesh_pipeline.hpp
  return make_graphics_pipeline(device_.device(), desc, "lit meshes");
}

}  // namespace mesen::render
