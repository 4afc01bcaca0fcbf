// The swapchain formats this runtime offers: the 8-bit colour formats hello_xr and mesen ask for
// (sRGB first, the runtime's preference) and the common depth formats, each only where the app's
// device can render to it.
#pragma once

#include <cstdint>
#include <vector>

#include <vulkan/vulkan.h>

#include "vulkan_device.hpp"

namespace mesen::simxr {

bool is_depth_format(VkFormat format);
// Every aspect of a format (depth and stencil for the combined ones), as barriers name them.
VkImageAspectFlags image_aspects(VkFormat format);
// Colour formats whose bytes are R, G, B, A in memory (else B, G, R, A).
bool is_rgba_order(VkFormat format);
std::vector<int64_t> supported_swapchain_formats(const VulkanDevice& device);

}  // namespace mesen::simxr
