#include "frame_capture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "png_file.hpp"
#include "swapchain.hpp"
#include "swapchain_formats.hpp"

namespace mesen::simxr {
namespace {

// A host-visible buffer on the app's device, freed on scope exit.
struct ReadbackBuffer {
  VulkanDevice& device;
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  ~ReadbackBuffer() {
    if (buffer != VK_NULL_HANDLE) device.destroy_buffer(device.device, buffer, nullptr);
    if (memory != VK_NULL_HANDLE) device.free_memory(device.device, memory, nullptr);
  }
  bool make(VkDeviceSize size) {
    const VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO, nullptr, 0, size,
                                  VK_BUFFER_USAGE_TRANSFER_DST_BIT, VK_SHARING_MODE_EXCLUSIVE, 0, nullptr};
    if (device.create_buffer(device.device, &info, nullptr, &buffer) != VK_SUCCESS) return false;
    VkMemoryRequirements needs{};
    device.get_buffer_memory_requirements(device.device, buffer, &needs);
    const int type = device.memory_type(needs.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT);
    if (type < 0) return false;
    const VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO, nullptr, needs.size,
                                     static_cast<uint32_t>(type)};
    return device.allocate_memory(device.device, &alloc, nullptr, &memory) == VK_SUCCESS &&
           device.bind_buffer_memory(device.device, buffer, memory, 0) == VK_SUCCESS;
  }
};

VkImageMemoryBarrier layout_barrier(VkImage image, uint32_t layer, VkImageLayout from, VkImageLayout to,
                                    VkAccessFlags src_access, VkAccessFlags dst_access) {
  VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  b.srcAccessMask = src_access;
  b.dstAccessMask = dst_access;
  b.oldLayout = from;
  b.newLayout = to;
  b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image;
  b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, layer, 1};
  return b;
}

// Copies one eye's rect into rgba (stride total_width pixels) at column x0.
bool read_eye(VulkanDevice& device, const XrSwapchainSubImage& sub, uint32_t x0, uint32_t total_width,
              std::vector<uint8_t>& rgba, std::string& error) {
  const XrSwapchain_T& swapchain = *sub.swapchain;
  const VkImage image = swapchain.images[static_cast<size_t>(swapchain.last_released)].image;
  const auto w = static_cast<uint32_t>(sub.imageRect.extent.width);
  const auto h = static_cast<uint32_t>(sub.imageRect.extent.height);
  ReadbackBuffer buffer{device};
  const VkDeviceSize size = VkDeviceSize{w} * h * 4;
  if (!buffer.make(size)) {
    error = "cannot allocate a readback buffer on the app's device";
    return false;
  }
  const VkResult r = device.run_commands([&](VkCommandBuffer commands) {
    // Released images are in COLOR_ATTACHMENT_OPTIMAL (XR_KHR_vulkan_enable); back there after.
    const VkImageMemoryBarrier to_src =
        layout_barrier(image, sub.imageArrayIndex, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                       VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT,
                       VK_ACCESS_TRANSFER_READ_BIT);
    device.cmd_pipeline_barrier(commands, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                                VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 0, nullptr, 1, &to_src);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, sub.imageArrayIndex, 1};
    region.imageOffset = {sub.imageRect.offset.x, sub.imageRect.offset.y, 0};
    region.imageExtent = {w, h, 1};
    device.cmd_copy_image_to_buffer(commands, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer.buffer, 1, &region);
    const VkImageMemoryBarrier back =
        layout_barrier(image, sub.imageArrayIndex, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                       VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_ACCESS_TRANSFER_READ_BIT,
                       VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT);
    const VkBufferMemoryBarrier to_host{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER, nullptr, VK_ACCESS_TRANSFER_WRITE_BIT,
                                        VK_ACCESS_HOST_READ_BIT, VK_QUEUE_FAMILY_IGNORED, VK_QUEUE_FAMILY_IGNORED,
                                        buffer.buffer, 0, VK_WHOLE_SIZE};
    device.cmd_pipeline_barrier(commands, VK_PIPELINE_STAGE_TRANSFER_BIT,
                                VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_HOST_BIT, 0, 0,
                                nullptr, 1, &to_host, 1, &back);
  });
  if (r != VK_SUCCESS) {
    error = "the readback copy failed on the app's queue (VkResult " + std::to_string(r) + ")";
    return false;
  }
  void* mapped = nullptr;
  if (device.map_memory(device.device, buffer.memory, 0, VK_WHOLE_SIZE, 0, &mapped) != VK_SUCCESS) {
    error = "cannot map the readback buffer";
    return false;
  }
  const VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE, nullptr, buffer.memory, 0, VK_WHOLE_SIZE};
  device.invalidate_mapped_memory_ranges(device.device, 1, &range);
  const auto* src = static_cast<const uint8_t*>(mapped);
  const bool rgba_order = is_rgba_order(swapchain.format);
  for (uint32_t y = 0; y < h; ++y) {
    for (uint32_t x = 0; x < w; ++x) {
      const uint8_t* p = src + (size_t{y} * w + x) * 4;
      uint8_t* q = rgba.data() + (size_t{y} * total_width + x0 + x) * 4;
      q[0] = rgba_order ? p[0] : p[2];
      q[1] = p[1];
      q[2] = rgba_order ? p[2] : p[0];
      q[3] = 255;  // the display is opaque
    }
  }
  device.unmap_memory(device.device, buffer.memory);
  return true;
}

}  // namespace

CaptureSettings capture_settings(const XrInstance_T& instance) {
  CaptureSettings settings;
  settings.dir = instance.scenario.capture_dir;
  if (const char* dir = std::getenv("MESEN_SIMXR_CAPTURE_DIR"); dir != nullptr && dir[0] != '\0') settings.dir = dir;
  settings.every_frames = instance.scenario.capture_every_frames;
  if (!settings.dir.empty() && settings.every_frames <= 0)
    settings.every_frames = static_cast<int64_t>(std::lround(instance.scenario.display_rate_hz));
  if (settings.every_frames <= 0) settings.dir.clear();
  return settings;
}

bool capture_projection(XrSession_T& session, const XrCompositionLayerProjection& layer, int64_t frame,
                        const std::string& dir, std::string& error) {
  if (!session.vulkan) return true;  // headless: nothing was drawn
  uint32_t total_width = 0;
  uint32_t height = 0;
  for (uint32_t v = 0; v < layer.viewCount; ++v) {
    const XrSwapchainSubImage& sub = layer.views[v].subImage;
    if (sub.swapchain->depth) {
      error = "a projection view names a depth swapchain";
      return false;
    }
    total_width += static_cast<uint32_t>(sub.imageRect.extent.width);
    height = std::max(height, static_cast<uint32_t>(sub.imageRect.extent.height));
  }
  std::vector<uint8_t> rgba(size_t{total_width} * height * 4, 0);
  uint32_t x0 = 0;
  for (uint32_t v = 0; v < layer.viewCount; ++v) {
    const XrSwapchainSubImage& sub = layer.views[v].subImage;
    if (!read_eye(*session.vulkan, sub, x0, total_width, rgba, error)) return false;
    x0 += static_cast<uint32_t>(sub.imageRect.extent.width);
  }
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06lld.png", static_cast<long long>(frame));
  return write_png_rgba(dir + "/" + name, total_width, height, rgba, error);
}

}  // namespace mesen::simxr
