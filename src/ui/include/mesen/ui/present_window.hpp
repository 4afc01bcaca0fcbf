// A window the studio's pictures are shown in: GLFW's window, its Vulkan surface and swapchain on
// the render::Device's queue, and a frame's steps (acquire, blit pictures in, draw over them in a
// render pass, present), none waiting past ~100 ms. The console draws its panels in the pass; the
// clean program window (for OBS's window capture) only blits the program.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

struct GLFWwindow;

namespace mesen::render {
class Device;
class OffscreenTarget;
}  // namespace mesen::render

namespace mesen::ui {

// What a window needs of the Vulkan instance (GLFW's surface extensions). Throws
// std::runtime_error saying why there is no window (no display: DISPLAY unset, GLFW's words).
std::vector<std::string> window_instance_extensions();
// The windows' input and events, once a frame (the console does it; without one, whoever shows
// a window).
void poll_window_events();

class PresentWindow {
 public:
  // Setup: throws std::runtime_error naming what failed. The device was made with
  // window_instance_extensions() and VK_KHR_swapchain.
  PresentWindow(render::Device& device, uint32_t width_px, uint32_t height_px, const std::string& title);
  ~PresentWindow();
  PresentWindow(const PresentWindow&) = delete;
  PresentWindow& operator=(const PresentWindow&) = delete;

  // One frame: false (and nothing drawn) when the window cannot take one now (the last frame
  // still on the GPU after 100 ms, no image free, the window closed or resized) or a call failed
  // (last_error()). Otherwise the image is cleared, each picture blitted into its rectangle,
  // `draw` records into the render pass over them (may be empty), and the frame is presented.
  struct Picture {
    const render::OffscreenTarget* target;
    float x, y, width, height;  // in the window's pixels
  };
  bool show(const std::vector<Picture>& pictures, const std::function<void(VkCommandBuffer)>& draw);

  GLFWwindow* glfw() const { return window_; }
  bool closed() const;
  uint32_t width_px() const { return extent_.width; }
  uint32_t height_px() const { return extent_.height; }
  VkRenderPass render_pass() const { return pass_; }
  VkFormat format() const { return format_; }
  bool is_srgb() const { return format_ == VK_FORMAT_B8G8R8A8_SRGB || format_ == VK_FORMAT_R8G8B8A8_SRGB; }
  uint32_t image_count() const { return uint32_t(images_.size()); }
  uint64_t frames_shown() const { return shown_; }
  const std::string& last_error() const { return error_; }

 private:
  static constexpr int kFramesInFlight = 2;
  void make_swapchain();
  void destroy_swapchain();
  void destroy();
  void fail(const std::string& what);

  render::Device& device_;
  uint32_t wanted_width_px_, wanted_height_px_;
  GLFWwindow* window_ = nullptr;
  VkSurfaceKHR surface_ = VK_NULL_HANDLE;
  VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  VkExtent2D extent_{};
  std::vector<VkImage> images_;
  std::vector<VkImageView> views_;
  std::vector<VkFramebuffer> framebuffers_;
  std::vector<VkSemaphore> rendered_;  // per swapchain image
  VkRenderPass pass_ = VK_NULL_HANDLE;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  std::array<VkCommandBuffer, kFramesInFlight> commands_{};
  std::array<VkFence, kFramesInFlight> fences_{};
  std::array<VkSemaphore, kFramesInFlight> acquired_{};
  int slot_ = 0;
  bool needs_new_swapchain_ = false;
  uint64_t shown_ = 0;
  std::string error_;
};

}  // namespace mesen::ui
