// Descriptor set layouts and pipeline layouts in one call each, as every pipeline of the renderer
// makes them (the meshes', the avatars' and skinning's, the dissolve's). Setup only: they throw
// VulkanError naming `what`.
#pragma once

#include "mesen/render/handles.hpp"

#include <vulkan/vulkan.h>

#include <span>
#include <vector>

namespace mesen::render {

UniqueDescriptorSetLayout make_set_layout(VkDevice device, const std::vector<VkDescriptorSetLayoutBinding>& bindings,
                                          const char* what);
UniquePipelineLayout make_pipeline_layout(VkDevice device, std::span<const VkDescriptorSetLayout> sets,
                                          std::span<const VkPushConstantRange> push_constants, const char* what);

}  // namespace mesen::render
