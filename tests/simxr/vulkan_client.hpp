// A Vulkan app of the simulated runtime, through the real loader: its Vulkan instance and device
// made by XR_KHR_vulkan_enable2 (or by the app itself, XR_KHR_vulkan_enable) with the Khronos
// validation layer on, every message it reports kept, a session bound to them, and images cleared
// to a colour the way a renderer would draw into them.
#pragma once

#include <vulkan/vulkan.h>  // before openxr_platform.h (XR_USE_GRAPHICS_API_VULKAN)

#include "loader_client.hpp"

#include <functional>
#include <string>
#include <vector>

namespace mesen::simxr::test {

enum class VulkanEnable { enable2, enable1 };

struct VulkanApp {
  // ask_requirements = false skips xrGetVulkanGraphicsRequirements(2)KHR (which the spec requires).
  explicit VulkanApp(const Client& client, VulkanEnable how = VulkanEnable::enable2, bool ask_requirements = true);
  ~VulkanApp();
  VulkanApp(const VulkanApp&) = delete;
  VulkanApp& operator=(const VulkanApp&) = delete;

  XrGraphicsBindingVulkanKHR binding() const;
  // Clears one layer of a swapchain image (in COLOR_ATTACHMENT_OPTIMAL, as acquired) and waits.
  void clear(VkImage image, uint32_t layer, VkClearColorValue colour);
  // Clears the depth of one layer of a depth swapchain image (in DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
  // as acquired; of format's aspects) and waits.
  void clear_depth(VkImage image, uint32_t layer, VkFormat format, float depth);

  std::string error;  // empty when the instance, device and queue were made
  std::vector<std::string> validation_messages;  // warnings and errors from the validation layer
  VkInstance instance = VK_NULL_HANDLE;
  VkPhysicalDevice physical_device = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  uint32_t queue_family = 0;
  VkQueue queue = VK_NULL_HANDLE;

 private:
  // Moves one layer of image from attachment to TRANSFER_DST, runs the clear, moves it back, waits.
  void clear_in_transfer_layout(VkImage image, const VkImageSubresourceRange& range, VkImageLayout attachment,
                                VkPipelineStageFlags stage, VkAccessFlags access,
                                const std::function<void(VkCommandBuffer)>& record);

  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkCommandPool pool_ = VK_NULL_HANDLE;
};

// A session bound to an app's Vulkan device; destroyed when done.
struct VulkanSession {
  VulkanSession(const Client& client, const VulkanApp& app);
  ~VulkanSession();
  VulkanSession(const VulkanSession&) = delete;
  VulkanSession& operator=(const VulkanSession&) = delete;

  XrResult create_result = XR_ERROR_RUNTIME_FAILURE;
  XrSession session = XR_NULL_HANDLE;
};

// What a swapchain (colour or depth) of one sample, face, layer and mip level is made with.
XrSwapchainCreateInfo plain_swapchain_info(uint32_t width, uint32_t height, int64_t format,
                                            XrSwapchainUsageFlags usage);

// A swapchain and its images; destroyed when done.
struct ClientSwapchain {
  ClientSwapchain(XrSession session, const XrSwapchainCreateInfo& info);
  ~ClientSwapchain();
  ClientSwapchain(const ClientSwapchain&) = delete;
  ClientSwapchain& operator=(const ClientSwapchain&) = delete;

  // Acquire, wait, fill (the acquired image), release: one rendered image.
  XrResult draw(const std::function<void(VkImage)>& fill);

  XrResult create_result = XR_ERROR_RUNTIME_FAILURE;
  XrSwapchain swapchain = XR_NULL_HANDLE;
  std::vector<VkImage> images;
  uint32_t width = 0;
  uint32_t height = 0;
};

// A colour swapchain of one sample, face, layer and mip level, drawn by clearing it.
struct ColourSwapchain : ClientSwapchain {
  ColourSwapchain(XrSession session, uint32_t width, uint32_t height, int64_t format = VK_FORMAT_R8G8B8A8_SRGB);
  XrResult draw(VulkanApp& app, VkClearColorValue colour);
};

// A depth swapchain of the same shape, drawn by clearing its depth.
struct DepthSwapchain : ClientSwapchain {
  DepthSwapchain(XrSession session, uint32_t width, uint32_t height, int64_t format = VK_FORMAT_D32_SFLOAT);
  XrResult draw(VulkanApp& app, float depth);
  VkFormat format;
};

// The extensions a Vulkan client enables.
inline const std::vector<const char*> vulkan2_extensions{XR_KHR_VULKAN_ENABLE2_EXTENSION_NAME};
inline const std::vector<const char*> vulkan1_extensions{XR_KHR_VULKAN_ENABLE_EXTENSION_NAME};

}  // namespace mesen::simxr::test
