// The fixed-function state every graphics pipeline of the renderer shares (dynamic rendering
// into OffscreenTarget's or ShadowMap's formats, triangle lists, glTF's counter-clockwise fronts,
// viewport and scissor dynamic), with what differs between them as fields: the lit meshes'
// (mesh_pipeline.cpp) and the avatars' (avatar_pipeline.cpp) pipelines are both made here.
#pragma once

#include "mesen/render/handles.hpp"

#include <vulkan/vulkan.h>

#include <span>

namespace mesen::render {

struct GraphicsPipelineDesc {
  std::span<const VkPipelineShaderStageCreateInfo> stages;
  std::span<const VkVertexInputBindingDescription> bindings;
  std::span<const VkVertexInputAttributeDescription> attributes;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  uint32_t view_mask = 0;          // must equal the pass's (OffscreenTarget::view_mask)
  bool shadow_map = false;         // into ShadowMap's depth alone, with a slope-scaled bias
  bool colour_writes = true;       // false: a view's depth pre-pass (its colour attachment untouched)
  bool blend = false;              // glTF alphaMode BLEND's "over"
  // The dissolve's: src × the blend constant's alpha + dst × (1 − it), the constants dynamic;
  // and no depth attachment.
  bool blend_by_constant = false;
  VkCullModeFlags cull = VK_CULL_MODE_BACK_BIT;
  VkCompareOp depth_compare = VK_COMPARE_OP_LESS;
  bool dynamic_cull_and_depth_write = false;  // set per draw (core in Vulkan 1.3)
};

// Throws VulkanError naming `what`.
UniquePipeline make_graphics_pipeline(VkDevice device, const GraphicsPipelineDesc& desc, const char* what);

}  // namespace mesen::render
