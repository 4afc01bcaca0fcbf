// vkUpdateDescriptorSets from DescriptorWrites (descriptor_writes.hpp).
#include "descriptor_writes.hpp"

#include <stdexcept>

namespace mesen::render {

void write_descriptors(VkDevice device, VkDescriptorSet set, std::initializer_list<DescriptorWrite> writes) {
  constexpr size_t max_writes = 16;
  if (writes.size() > max_writes) throw std::invalid_argument("write_descriptors: more than 16 bindings");
  VkWriteDescriptorSet out[max_writes];
  uint32_t n = 0;
  for (const DescriptorWrite& w : writes) {
    VkWriteDescriptorSet& v = out[n++];
    v = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    v.dstSet = set;
    v.dstBinding = w.binding;
    v.descriptorCount = 1;
    v.descriptorType = w.type;
    if (w.type == VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER)
      v.pImageInfo = &w.image;
    else
      v.pBufferInfo = &w.buffer;
  }
  vkUpdateDescriptorSets(device, n, out, 0, nullptr);
}

}  // namespace mesen::render
