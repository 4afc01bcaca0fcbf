#include "frame_capture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "frame_layers.hpp"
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

// How a released image of a swapchain is read: its aspect, where it stands between frames
// (XR_KHR_vulkan_enable: the attachment layout), and what a texel copies out as.
struct ImageReading {
  VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;          // what is copied
  VkImageAspectFlags barrier_aspects = VK_IMAGE_ASPECT_COLOR_BIT;  // every aspect of the format
  VkImageLayout layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  VkPipelineStageFlags stage = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  VkAccessFlags access = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  uint32_t texel_bytes = 4;
};

ImageReading reading_of(const XrSwapchain_T& swapchain) {
  if (!swapchain.depth) return {};
  // Only the depth aspect is copied; D16 copies 2 bytes a texel, the others 4 (D24 as X8_D24).
  return {VK_IMAGE_ASPECT_DEPTH_BIT, image_aspects(swapchain.format), VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
          VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT,
          VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, swapchain.format == VK_FORMAT_D16_UNORM ? 2u : 4u};
}

VkImageMemoryBarrier layout_barrier(VkImage image, VkImageAspectFlags aspects, uint32_t layer, VkImageLayout from,
                                    VkImageLayout to, VkAccessFlags src_access, VkAccessFlags dst_access) {
  VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  b.srcAccessMask = src_access;
  b.dstAccessMask = dst_access;
  b.oldLayout = from;
  b.newLayout = to;
  b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image;
  b.subresourceRange = {aspects, 0, 1, layer, 1};
  return b;
}

// Copies a sub-image of the swapchain's last released image to texels (tightly packed rows, as
// the image stores them), and leaves the image where it was.
bool read_sub_image(VulkanDevice& device, const XrSwapchainSubImage& sub, std::vector<uint8_t>& texels,
                    std::string& error) {
  const XrSwapchain_T& swapchain = *sub.swapchain;
  const VkImage image = swapchain.images[static_cast<size_t>(swapchain.last_released)].image;
  const ImageReading how = reading_of(swapchain);
  const auto w = static_cast<uint32_t>(sub.imageRect.extent.width);
  const auto h = static_cast<uint32_t>(sub.imageRect.extent.height);
  ReadbackBuffer buffer{device};
  const VkDeviceSize size = VkDeviceSize{w} * h * how.texel_bytes;
  if (!buffer.make(size)) {
    error = "cannot allocate a readback buffer on the app's device";
    return false;
  }
  const VkResult r = device.run_commands([&](VkCommandBuffer commands) {
    const VkImageMemoryBarrier to_src = layout_barrier(image, how.barrier_aspects, sub.imageArrayIndex, how.layout,
                                                       VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, how.access,
                                                       VK_ACCESS_TRANSFER_READ_BIT);
    device.cmd_pipeline_barrier(commands, how.stage, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 0, nullptr, 1,
                                &to_src);
    VkBufferImageCopy region{};
    region.imageSubresource = {how.aspect, 0, sub.imageArrayIndex, 1};
    region.imageOffset = {sub.imageRect.offset.x, sub.imageRect.offset.y, 0};
    region.imageExtent = {w, h, 1};
    device.cmd_copy_image_to_buffer(commands, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer.buffer, 1, &region);
    const VkImageMemoryBarrier back = layout_barrier(image, how.barrier_aspects, sub.imageArrayIndex,
                                                     VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, how.layout,
                                                     VK_ACCESS_TRANSFER_READ_BIT, how.access);
    const VkBufferMemoryBarrier to_host{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER, nullptr, VK_ACCESS_TRANSFER_WRITE_BIT,
                                        VK_ACCESS_HOST_READ_BIT, VK_QUEUE_FAMILY_IGNORED, VK_QUEUE_FAMILY_IGNORED,
                                        buffer.buffer, 0, VK_WHOLE_SIZE};
    device.cmd_pipeline_barrier(commands, VK_PIPELINE_STAGE_TRANSFER_BIT, how.stage | VK_PIPELINE_STAGE_HOST_BIT, 0, 0,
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
  texels.assign(src, src + size);
  device.unmap_memory(device.device, buffer.memory);
  return true;
}

// One eye's colour texels into rgba (stride total_width pixels) at column x0.
void place_colour(const XrSwapchain_T& swapchain, const std::vector<uint8_t>& texels, uint32_t w, uint32_t h,
                  uint32_t x0, uint32_t total_width, std::vector<uint8_t>& rgba) {
  const bool rgba_order = is_rgba_order(swapchain.format);
  for (uint32_t y = 0; y < h; ++y) {
    for (uint32_t x = 0; x < w; ++x) {
      const uint8_t* p = texels.data() + (size_t{y} * w + x) * 4;
      uint8_t* q = rgba.data() + (size_t{y} * total_width + x0 + x) * 4;
      q[0] = rgba_order ? p[0] : p[2];
      q[1] = p[1];
      q[2] = rgba_order ? p[2] : p[0];
      q[3] = 255;  // the display is opaque
    }
  }
}

// One eye's depth texels, as depth in [0, 1], into 16-bit grey (stride total_width) at column x0.
void place_depth(const XrSwapchain_T& swapchain, const std::vector<uint8_t>& texels, uint32_t w, uint32_t h,
                 uint32_t x0, uint32_t total_width, std::vector<uint16_t>& grey) {
  for (uint32_t y = 0; y < h; ++y) {
    for (uint32_t x = 0; x < w; ++x) {
      const size_t i = size_t{y} * w + x;
      double depth = 0.0;
      if (swapchain.format == VK_FORMAT_D16_UNORM) {
        uint16_t v = 0;
        std::memcpy(&v, texels.data() + i * 2, 2);
        depth = v / 65535.0;
      } else if (swapchain.format == VK_FORMAT_D24_UNORM_S8_UINT) {
        uint32_t v = 0;
        std::memcpy(&v, texels.data() + i * 4, 4);
        depth = (v & 0xffffffu) / 16777215.0;
      } else {
        float v = 0.0f;
        std::memcpy(&v, texels.data() + i * 4, 4);
        depth = std::clamp(static_cast<double>(v), 0.0, 1.0);
      }
      grey[size_t{y} * total_width + x0 + x] = static_cast<uint16_t>(std::lround(depth * 65535.0));
    }
  }
}

// frame_<n>.png of the layer's colour; depth_<n>.png of its depth infos' images where given.
std::string frame_file(const std::string& dir, const char* kind, int64_t frame) {
  char name[40];
  std::snprintf(name, sizeof name, "%s_%06lld.png", kind, static_cast<long long>(frame));
  return dir + "/" + name;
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
  const char* depth = std::getenv("MESEN_SIMXR_CAPTURE_DEPTH");
  settings.depth = depth != nullptr && std::string(depth) == "1";
  return settings;
}

bool capture_projection(XrSession_T& session, const XrCompositionLayerProjection& layer, int64_t frame,
                        const CaptureSettings& settings, std::string& error) {
  if (!session.vulkan) return true;  // headless: nothing was drawn
  uint32_t total_width = 0;
  uint32_t height = 0;
  bool depth_everywhere = true;
  for (uint32_t v = 0; v < layer.viewCount; ++v) {
    const XrSwapchainSubImage& sub = layer.views[v].subImage;
    if (sub.swapchain->depth) {
      error = "a projection view names a depth swapchain";
      return false;
    }
    total_width += static_cast<uint32_t>(sub.imageRect.extent.width);
    height = std::max(height, static_cast<uint32_t>(sub.imageRect.extent.height));
    const XrCompositionLayerDepthInfoKHR* depth = depth_info_of(*session.instance, layer.views[v]);
    depth_everywhere = depth_everywhere && depth != nullptr &&
                       depth->subImage.imageRect.extent.width == sub.imageRect.extent.width &&
                       depth->subImage.imageRect.extent.height == sub.imageRect.extent.height;
  }
  std::vector<uint8_t> rgba(size_t{total_width} * height * 4, 0);
  std::vector<uint16_t> grey;
  if (settings.depth && depth_everywhere) grey.assign(size_t{total_width} * height, 0);
  std::vector<uint8_t> texels;
  uint32_t x0 = 0;
  for (uint32_t v = 0; v < layer.viewCount; ++v) {
    const XrSwapchainSubImage& sub = layer.views[v].subImage;
    const auto w = static_cast<uint32_t>(sub.imageRect.extent.width);
    const auto h = static_cast<uint32_t>(sub.imageRect.extent.height);
    if (!read_sub_image(*session.vulkan, sub, texels, error)) return false;
    place_colour(*sub.swapchain, texels, w, h, x0, total_width, rgba);
    if (!grey.empty()) {
      const XrSwapchainSubImage& depth_sub = depth_info_of(*session.instance, layer.views[v])->subImage;
      if (!read_sub_image(*session.vulkan, depth_sub, texels, error)) return false;
      place_depth(*depth_sub.swapchain, texels, w, h, x0, total_width, grey);
    }
    x0 += w;
  }
  if (!write_png_rgba(frame_file(settings.dir, "frame", frame), total_width, height, rgba, error)) return false;
  if (settings.depth && grey.empty()) {
    error = "depth capture asked (MESEN_SIMXR_CAPTURE_DEPTH=1), but not every view of the projection layer has an "
            "XrCompositionLayerDepthInfoKHR of its own size (XR_KHR_composition_layer_depth enabled?)";
    return false;
  }
  return grey.empty() || write_png_grey16(frame_file(settings.dir, "depth", frame), total_width, height, grey, error);
}

}  // namespace mesen::simxr
