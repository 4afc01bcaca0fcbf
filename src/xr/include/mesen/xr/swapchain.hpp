// The headset's swapchains for both eyes, each one image array of two layers (left eye layer 0):
// colour in R8G8B8A8_SRGB (the renderer's colour format, and sRGB as the compositor expects it
// first), made for colour attachment and copies; depth (XR_KHR_composition_layer_depth) in
// D32_SFLOAT, the renderer's depth, made for depth attachment and copies in. Their Vulkan images,
// and acquire → wait → release per frame.
#pragma once

#include <vulkan/vulkan.h>
#include <openxr/openxr.h>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace mesen::xr {

// The format the renderer draws in when the runtime offers it, else -1. formats: the runtime's,
// in its order of preference.
int64_t choose_color_format(std::span<const int64_t> formats);
// "R8G8B8A8_SRGB, B8G8R8A8_SRGB, 43": for the message when none will do.
std::string format_list(std::span<const int64_t> formats);

enum class SwapchainKind { color, depth };

class StereoSwapchain {
 public:
  // Throws std::runtime_error naming what the runtime offers when it has not the format, and
  // XrCallError for a failing call.
  StereoSwapchain(XrSession session, uint32_t eye_width_px, uint32_t eye_height_px, SwapchainKind kind = SwapchainKind::color);
  ~StereoSwapchain();
  StereoSwapchain(const StereoSwapchain&) = delete;
  StereoSwapchain& operator=(const StereoSwapchain&) = delete;

  XrSwapchain handle() const { return swapchain_; }
  const std::vector<VkImage>& images() const { return images_; }
  uint32_t width_px() const { return width_px_; }
  uint32_t height_px() const { return height_px_; }

  // xrAcquireSwapchainImage then xrWaitSwapchainImage (at most timeout_ns; XR_TIMEOUT_EXPIRED
  // is returned as is, and the image stays acquired to be waited on next time).
  XrResult acquire(uint32_t& index, XrDuration timeout_ns);
  XrResult release();

 private:
  XrSwapchain swapchain_ = XR_NULL_HANDLE;
  std::vector<VkImage> images_;
  uint32_t width_px_, height_px_;
  bool waiting_ = false;  // acquired, not yet waited on
  uint32_t acquired_ = 0;
};

}  // namespace mesen::xr
