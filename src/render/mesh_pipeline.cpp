// Pipeline state for lit meshes (mesh_pipeline.hpp).
#include "mesh_pipeline.hpp"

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

  const VkDescriptorSetLayoutBinding bindings[3] = {
      {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
      {1, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 1, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT,
       nullptr},
      {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}};
  VkDescriptorSetLayoutCreateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  set_info.bindingCount = 3;
  set_info.pBindings = bindings;
  VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
  vk_check(vkCreateDescriptorSetLayout(d, &set_info, nullptr, &set_layout), "vkCreateDescriptorSetLayout (light)");
  set_layout_ = UniqueDescriptorSetLayout(d, set_layout);

  VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(DrawConstants)};
  VkPipelineLayoutCreateInfo layout_info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layout_info.setLayoutCount = 1;
  layout_info.pSetLayouts = &set_layout;
  layout_info.pushConstantRangeCount = 1;
  layout_info.pPushConstantRanges = &push;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  vk_check(vkCreatePipelineLayout(d, &layout_info, nullptr, &layout), "vkCreatePipelineLayout (meshes)");
  layout_ = UniquePipelineLayout(d, layout);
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
  VkPipelineVertexInputStateCreateInfo vertex_input{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  vertex_input.vertexBindingDescriptionCount = 3;
  vertex_input.pVertexBindingDescriptions = bindings;
  vertex_input.vertexAttributeDescriptionCount = 3;
  vertex_input.pVertexAttributeDescriptions = attributes;
  VkPipelineInputAssemblyStateCreateInfo input_assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  input_assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  viewport.viewportCount = 1;
  viewport.scissorCount = 1;
  VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  raster.polygonMode = VK_POLYGON_MODE_FILL;
  raster.cullMode = VK_CULL_MODE_BACK_BIT;
  // glTF's counter-clockwise front faces stay counter-clockwise in Vulkan's y-down framebuffer
  // because clip_from_view flips y (spec 28.7.1: the winding is taken in framebuffer coordinates).
  raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  raster.lineWidth = 1.0f;
  if (depth_only) {  // shadow_pipeline(): see mesh_pipeline.hpp
    raster.cullMode = VK_CULL_MODE_FRONT_BIT;
    raster.depthBiasEnable = VK_TRUE;
    raster.depthBiasConstantFactor = 1.0f;
    raster.depthBiasSlopeFactor = 1.5f;
  }
  VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  multisample.rasterizationSamples = samples;
  VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  depth.depthTestEnable = VK_TRUE;
  depth.depthWriteEnable = VK_TRUE;
  depth.depthCompareOp = VK_COMPARE_OP_LESS;
  VkPipelineColorBlendAttachmentState blend_attachment{};
  blend_attachment.colorWriteMask =
      VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
  VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  blend.attachmentCount = depth_only ? 0 : 1;
  blend.pAttachments = &blend_attachment;
  const VkDynamicState dynamic_states[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dynamic.dynamicStateCount = 2;
  dynamic.pDynamicStates = dynamic_states;

  const VkFormat color_format = OffscreenTarget::color_format;
  VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
  rendering.viewMask = view_mask;  // must equal the pass's (OffscreenTarget::view_mask)
  rendering.colorAttachmentCount = depth_only ? 0 : 1;
  rendering.pColorAttachmentFormats = &color_format;
  rendering.depthAttachmentFormat = depth_only ? ShadowMap::format : OffscreenTarget::depth_format;

  VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO, &rendering};
  info.stageCount = depth_only ? 1 : 2;  // depth only: no fragment shader
  info.pStages = stages;
  info.pVertexInputState = &vertex_input;
  info.pInputAssemblyState = &input_assembly;
  info.pViewportState = &viewport;
  info.pRasterizationState = &raster;
  info.pMultisampleState = &multisample;
  info.pDepthStencilState = &depth;
  info.pColorBlendState = &blend;
  info.pDynamicState = &dynamic;
  info.layout = layout_.get();
  VkPipeline pipeline = VK_NULL_HANDLE;
  vk_check(vkCreateGraphicsPipelines(device_.device(), VK_NULL_HANDLE, 1, &info, nullptr, &pipeline),
           "vkCreateGraphicsPipelines (meshes)");
  return UniquePipeline(device_.device(), pipeline);
}

}  // namespace mesen::render
