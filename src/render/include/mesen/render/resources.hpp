// Buffers and images with their memory from the device's allocator, each one owner.
#pragma once

#include "mesen/render/device.hpp"
#include "mesen/render/handles.hpp"
#include "mesen/render/memory.hpp"

#include <string>

namespace mesen::render {

struct Buffer {
  Allocation memory;  // declared first: the buffer goes before its memory
  UniqueBuffer buffer;
  VkDeviceSize size_bytes = 0;

  VkBuffer get() const { return buffer.get(); }
};

// Host-visible buffers are mapped (memory.mapped()); device-local ones are filled by copies.
Buffer make_buffer(Device& device, VkDeviceSize size_bytes, VkBufferUsageFlags usage, bool host_visible,
                   const std::string& what);
// Makes a host write visible to the device where the memory type is not coherent.
void flush_host_writes(Device& device, const Buffer& buffer);
// Makes device writes visible to the host where the memory type is not coherent.
void invalidate_for_host_reads(Device& device, const Buffer& buffer);

struct ImageDesc {
  uint32_t width_px = 0;
  uint32_t height_px = 0;
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkImageUsageFlags usage = 0;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
  uint32_t layers = 1;  // array layers; more than 1 gets a 2D_ARRAY view of all of them
  uint32_t mip_levels = 1;  // the view sees every level
};

struct Image {
  Allocation memory;
  UniqueImage image;
  UniqueImageView view;
  ImageDesc desc;

  VkImage get() const { return image.get(); }
};

// A 2D, one-level, optimal-tiling image (desc.layers layers) in device-local memory with a view.
Image make_image(Device& device, const ImageDesc& desc, const std::string& what);

}  // namespace mesen::render
