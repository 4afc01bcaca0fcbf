// Writing a descriptor set's bindings in one call: each binding one buffer or one image, as
// every set of the renderer has them (the frame sets, the light set, the materials).
#pragma once

#include <vulkan/vulkan.h>

#include <initializer_list>

namespace mesen::render {

struct DescriptorWrite {
  uint32_t binding = 0;
  VkDescriptorType type = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
  VkDescriptorBufferInfo buffer{};  // for buffer types
  VkDescriptorImageInfo image{};    // for COMBINED_IMAGE_SAMPLER
};

inline DescriptorWrite buffer_write(uint32_t binding, VkDescriptorType type, VkBuffer buffer,
                                    VkDeviceSize range = VK_WHOLE_SIZE) {
  return {binding, type, {buffer, 0, range}, {}};
}
inline DescriptorWrite image_write(uint32_t binding, VkSampler sampler, VkImageView view, VkImageLayout layout) {
  return {binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, {}, {sampler, view, layout}};
}

// At most 16 bindings a call.
void write_descriptors(VkDevice device, VkDescriptorSet set, std::initializer_list<DescriptorWrite> writes);

}  // namespace mesen::render
