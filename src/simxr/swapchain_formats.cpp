#include "swapchain_formats.hpp"

namespace mesen::simxr {
namespace {

constexpr VkFormat color_formats[] = {VK_FORMAT_R8G8B8A8_SRGB, VK_FORMAT_B8G8R8A8_SRGB, VK_FORMAT_R8G8B8A8_UNORM,
                                      VK_FORMAT_B8G8R8A8_UNORM};
constexpr VkFormat depth_formats[] = {VK_FORMAT_D32_SFLOAT, VK_FORMAT_D16_UNORM, VK_FORMAT_D24_UNORM_S8_UINT,
                                      VK_FORMAT_D32_SFLOAT_S8_UINT};

}  // namespace

bool is_depth_format(VkFormat format) {
  for (VkFormat f : depth_formats)
    if (f == format) return true;
  return false;
}

VkImageAspectFlags image_aspects(VkFormat format) {
  if (format == VK_FORMAT_D24_UNORM_S8_UINT || format == VK_FORMAT_D32_SFLOAT_S8_UINT)
    return VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT;
  return is_depth_format(format) ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT;
}

bool is_rgba_order(VkFormat format) { return format == VK_FORMAT_R8G8B8A8_SRGB || format == VK_FORMAT_R8G8B8A8_UNORM; }

std::vector<int64_t> supported_swapchain_formats(const VulkanDevice& device) {
  std::vector<int64_t> formats;
  // Images must also be copyable out, for frame capture.
  for (VkFormat f : color_formats)
    if (device.supports_format(f, VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT | VK_FORMAT_FEATURE_TRANSFER_SRC_BIT))
      formats.push_back(f);
  for (VkFormat f : depth_formats)
    if (device.supports_format(f, VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_FORMAT_FEATURE_TRANSFER_SRC_BIT))
      formats.push_back(f);
  return formats;
}

}  // namespace mesen::simxr
