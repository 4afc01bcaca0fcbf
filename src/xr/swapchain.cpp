#include "mesen/xr/swapchain.hpp"

#include <algorithm>

#include <vulkan/vulkan.h>
#include <openxr/openxr_platform.h>

#include "mesen/xr/xr_result.hpp"

namespace mesen::xr {

int64_t choose_color_format(std::span<const int64_t> formats) {
  const auto it = std::find(formats.begin(), formats.end(), int64_t(VK_FORMAT_R8G8B8A8_SRGB));
  return it == formats.end() ? -1 : *it;
}

std::string format_list(std::span<const int64_t> formats) {
  std::string out;
  for (const int64_t f : formats) {
    const char* name = f == VK_FORMAT_R8G8B8A8_SRGB   ? "R8G8B8A8_SRGB"
                       : f == VK_FORMAT_B8G8R8A8_SRGB ? "B8G8R8A8_SRGB"
                       : f == VK_FORMAT_R8G8B8A8_UNORM ? "R8G8B8A8_UNORM"
                       : f == VK_FORMAT_B8G8R8A8_UNORM ? "B8G8R8A8_UNORM"
                       : f == VK_FORMAT_D32_SFLOAT   ? "D32_SFLOAT"
                       : f == VK_FORMAT_D16_UNORM    ? "D16_UNORM"
                                                       : nullptr;
    out += (out.empty() ? "" : ", ") + (name != nullptr ? std::string(name) : std::to_string(f));
  }
  return out.empty() ? "none" : out;
}

StereoSwapchain::StereoSwapchain(XrSession session, uint32_t eye_width_px, uint32_t eye_height_px, SwapchainKind kind)
    : width_px_(eye_width_px), height_px_(eye_height_px) {
  uint32_t count = 0;
  check(xrEnumerateSwapchainFormats(session, 0, &count, nullptr), "xrEnumerateSwapchainFormats");
  std::vector<int64_t> formats(count);
  check(xrEnumerateSwapchainFormats(session, count, &count, formats.data()), "xrEnumerateSwapchainFormats");
  const bool depth = kind == SwapchainKind::depth;
  const auto d32 = std::find(formats.begin(), formats.end(), int64_t(VK_FORMAT_D32_SFLOAT));
  const int64_t format = depth ? (d32 == formats.end() ? -1 : *d32) : choose_color_format(formats);
  if (format < 0)
    throw std::runtime_error(std::string("the OpenXR runtime offers no ") + (depth ? "D32_SFLOAT" : "R8G8B8A8_SRGB") +
                             " swapchain, the renderer's " + (depth ? "depth" : "colour") + " format (it offers " +
                             format_list(formats) + ")");
  XrSwapchainCreateInfo info{XR_TYPE_SWAPCHAIN_CREATE_INFO};
  // Colour: copies both ways (readback, and stereo drawn layer by layer where multiview is not
  // trusted); depth: the renderer's depth copied in.
  info.usageFlags = depth ? XR_SWAPCHAIN_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | XR_SWAPCHAIN_USAGE_TRANSFER_DST_BIT
                          : XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT | XR_SWAPCHAIN_USAGE_TRANSFER_SRC_BIT |
                                XR_SWAPCHAIN_USAGE_TRANSFER_DST_BIT;
  info.format = format;
  info.sampleCount = 1;
  info.width = eye_width_px;
  info.height = eye_height_px;
  info.faceCount = 1;
  info.arraySize = 2;
  info.mipCount = 1;
  check(xrCreateSwapchain(session, &info, &swapchain_), "xrCreateSwapchain");
  try {
    check(xrEnumerateSwapchainImages(swapchain_, 0, &count, nullptr), "xrEnumerateSwapchainImages");
    std::vector<XrSwapchainImageVulkan2KHR> images(count, {XR_TYPE_SWAPCHAIN_IMAGE_VULKAN2_KHR});
    check(xrEnumerateSwapchainImages(swapchain_, count, &count,
                                     reinterpret_cast<XrSwapchainImageBaseHeader*>(images.data())),
          "xrEnumerateSwapchainImages");
    for (const auto& image : images) images_.push_back(image.image);
  } catch (...) {
    xrDestroySwapchain(swapchain_);
    throw;
  }
}

StereoSwapchain::~StereoSwapchain() {
  if (swapchain_ != XR_NULL_HANDLE) xrDestroySwapchain(swapchain_);
}

XrResult StereoSwapchain::acquire(uint32_t& index, XrDuration timeout_ns) {
  if (!waiting_) {
    XrSwapchainImageAcquireInfo acquire_info{XR_TYPE_SWAPCHAIN_IMAGE_ACQUIRE_INFO};
    const XrResult r = xrAcquireSwapchainImage(swapchain_, &acquire_info, &acquired_);
    if (XR_FAILED(r)) return r;
    waiting_ = true;
  }
  XrSwapchainImageWaitInfo wait_info{XR_TYPE_SWAPCHAIN_IMAGE_WAIT_INFO};
  wait_info.timeout = timeout_ns;
  const XrResult r = xrWaitSwapchainImage(swapchain_, &wait_info);
  if (r == XR_SUCCESS) {
    waiting_ = false;
    index = acquired_;
  }
  return r;
}

XrResult StereoSwapchain::release() {
  XrSwapchainImageReleaseInfo info{XR_TYPE_SWAPCHAIN_IMAGE_RELEASE_INFO};
  return xrReleaseSwapchainImage(swapchain_, &info);
}

}  // namespace mesen::xr
