// A swapchain: images made on the app's Vulkan device, handed out in turn (spec §10.1
// "Swapchains"): acquire, wait, release, in that order, oldest first.
#pragma once

#include <cstdint>
#include <deque>
#include <vector>

#include "runtime.hpp"

struct XrSwapchain_T {
  struct Image {
    VkImage image = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
  };
  XrSession_T* session = nullptr;
  XrSwapchainCreateInfo info{};  // as created (next cleared)
  VkFormat format = VK_FORMAT_UNDEFINED;
  bool depth = false;  // a depth (or depth-stencil) format
  std::vector<Image> images;
  uint32_t next_image = 0;        // the index xrAcquireSwapchainImage hands out next
  std::deque<uint32_t> acquired;  // acquired and not yet released, oldest first
  bool oldest_waited = false;     // the oldest acquired has been waited on (and not yet released)
  int64_t last_released = -1;     // the image the compositor would show; -1 before the first release
  bool static_acquired = false;   // a STATIC_IMAGE swapchain is acquired once, ever
};

namespace mesen::simxr {

// Frees a swapchain's images after its device's queue is idle (lock held).
void destroy_swapchain_locked(XrSwapchain_T* swapchain);

}  // namespace mesen::simxr
