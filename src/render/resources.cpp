// Buffer and image creation over the sub-allocator (resources.hpp).
#include "mesen/render/resources.hpp"

#include "mesen/render/vk_check.hpp"

namespace mesen::render {
namespace {

std::string call(const char* name, const std::string& what) { return std::string(name) + " (" + what + ")"; }

VkMappedMemoryRange whole_range(const Device& device, const Allocation& memory) {
  // A non-coherent range must start on a multiple of nonCoherentAtomSize and end on one or at
  // the end of the mapping (spec 11.2.2, VkMappedMemoryRange); blocks are mapped whole, so round
  // the start down and run to the block's end.
  const VkDeviceSize atom = device.properties().limits.nonCoherentAtomSize;
  VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
  range.memory = memory.memory();
  range.offset = memory.offset() / atom * atom;
  range.size = VK_WHOLE_SIZE;
  return range;
}

}  // namespace

Buffer make_buffer(Device& device, VkDeviceSize size_bytes, VkBufferUsageFlags usage, bool host_visible,
                   const std::string& what) {
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size_bytes;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VkBuffer handle = VK_NULL_HANDLE;
  vk_check(vkCreateBuffer(device.device(), &info, nullptr, &handle), call("vkCreateBuffer", what).c_str());
  Buffer b;
  b.buffer = UniqueBuffer(device.device(), handle);
  b.size_bytes = size_bytes;
  VkMemoryRequirements requirements{};
  vkGetBufferMemoryRequirements(device.device(), handle, &requirements);
  const VkMemoryPropertyFlags required = host_visible ? VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT : 0;
  const VkMemoryPropertyFlags preferred =
      host_visible ? VK_MEMORY_PROPERTY_HOST_COHERENT_BIT : VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
  b.memory = device.allocator().allocate(requirements, required, preferred, what);
  vk_check(vkBindBufferMemory(device.device(), handle, b.memory.memory(), b.memory.offset()),
           call("vkBindBufferMemory", what).c_str());
  return b;
}

void flush_host_writes(Device& device, const Buffer& buffer) {
  if (buffer.memory.host_coherent()) return;
  const VkMappedMemoryRange range = whole_range(device, buffer.memory);
  vk_check(vkFlushMappedMemoryRanges(device.device(), 1, &range), "vkFlushMappedMemoryRanges");
}

void invalidate_for_host_reads(Device& device, const Buffer& buffer) {
  if (buffer.memory.host_coherent()) return;
  const VkMappedMemoryRange range = whole_range(device, buffer.memory);
  vk_check(vkInvalidateMappedMemoryRanges(device.device(), 1, &range), "vkInvalidateMappedMemoryRanges");
}

Image make_image(Device& device, const ImageDesc& desc, const std::string& what) {
  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = desc.format;
  info.extent = {desc.width_px, desc.height_px, 1};
  info.mipLevels = desc.mip_levels;
  info.arrayLayers = desc.layers;
  info.samples = desc.samples;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = desc.usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkImage handle = VK_NULL_HANDLE;
  vk_check(vkCreateImage(device.device(), &info, nullptr, &handle), call("vkCreateImage", what).c_str());
  Image image;
  image.image = UniqueImage(device.device(), handle);
  image.desc = desc;
  VkMemoryRequirements requirements{};
  vkGetImageMemoryRequirements(device.device(), handle, &requirements);
  image.memory = device.allocator().allocate(requirements, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, 0, what);
  vk_check(vkBindImageMemory(device.device(), handle, image.memory.memory(), image.memory.offset()),
           call("vkBindImageMemory", what).c_str());

  VkImageViewCreateInfo view_info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  view_info.image = handle;
  view_info.viewType = desc.layers > 1 ? VK_IMAGE_VIEW_TYPE_2D_ARRAY : VK_IMAGE_VIEW_TYPE_2D;
  view_info.format = desc.format;
  view_info.subresourceRange = {desc.aspect, 0, desc.mip_levels, 0, desc.layers};
  VkImageView view = VK_NULL_HANDLE;
  vk_check(vkCreateImageView(device.device(), &view_info, nullptr, &view), call("vkCreateImageView", what).c_str());
  image.view = UniqueImageView(device.device(), view);
  return image;
}

}  // namespace mesen::render
