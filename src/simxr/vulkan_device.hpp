// The app's Vulkan device as the runtime uses it (XR_KHR_vulkan_enable2 / vulkan_enable): the
// functions it needs, fetched through the app's vkGetInstanceProcAddr so that the app's layers see
// the runtime's calls too, the queue the graphics binding names, and one command pool for the
// runtime's own short jobs (layout transitions, frame capture copies).
#pragma once

#include <vulkan/vulkan.h>

#include <functional>
#include <memory>
#include <string>

namespace mesen::simxr {

// What an instance has been told and has handed out so far (the spec orders these calls).
struct VulkanInstanceState {
  bool requirements_queried = false;  // xrGetVulkanGraphicsRequirements(2)KHR was called
  VkPhysicalDevice physical_device = VK_NULL_HANDLE;  // the one xrGetVulkanGraphicsDevice(2)KHR returned
  VkInstance instance = VK_NULL_HANDLE;               // the VkInstance it was asked about
  // The app's vkGetInstanceProcAddr (from xrCreateVulkanInstanceKHR), else the Vulkan loader's.
  PFN_vkGetInstanceProcAddr get_instance_proc_addr = nullptr;
};

// The Vulkan API version range this runtime works with: it uses only Vulkan 1.0 core calls.
inline constexpr uint32_t vulkan_min_api_version = VK_MAKE_API_VERSION(0, 1, 0, 0);
inline constexpr uint32_t vulkan_max_api_version = VK_MAKE_API_VERSION(0, 1, 3, 0);

// Picks the physical device an app should use: the first discrete GPU, else the first device
// (lavapipe on CI). VK_NULL_HANDLE with a message when there is none.
VkPhysicalDevice choose_physical_device(PFN_vkGetInstanceProcAddr get_proc, VkInstance instance, std::string& error);

struct VulkanBindingInfo {
  PFN_vkGetInstanceProcAddr get_instance_proc_addr = nullptr;
  VkInstance instance = VK_NULL_HANDLE;
  VkPhysicalDevice physical_device = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  uint32_t queue_family_index = 0;
  uint32_t queue_index = 0;
};

class VulkanDevice {
 public:
  // Null with a message when a function is missing or the queue or pool cannot be had.
  static std::unique_ptr<VulkanDevice> open(const VulkanBindingInfo& binding, std::string& error);
  ~VulkanDevice();
  VulkanDevice(const VulkanDevice&) = delete;
  VulkanDevice& operator=(const VulkanDevice&) = delete;

  // Records commands into a fresh command buffer, submits it on the binding's queue after what
  // the app submitted there, and waits for it (the spec lets the runtime use that queue during
  // xrCreateSwapchain, xrReleaseSwapchainImage and xrEndFrame).
  VkResult run_commands(const std::function<void(VkCommandBuffer)>& record);
  // Index of a memory type allowed by type_bits with all of flags, or -1.
  int memory_type(uint32_t type_bits, VkMemoryPropertyFlags flags) const;
  bool supports_format(VkFormat format, VkFormatFeatureFlags features) const;

  VkDevice device = VK_NULL_HANDLE;
  VkPhysicalDevice physical_device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;

  PFN_vkCreateImage create_image = nullptr;
  PFN_vkDestroyImage destroy_image = nullptr;
  PFN_vkGetImageMemoryRequirements get_image_memory_requirements = nullptr;
  PFN_vkAllocateMemory allocate_memory = nullptr;
  PFN_vkFreeMemory free_memory = nullptr;
  PFN_vkBindImageMemory bind_image_memory = nullptr;
  PFN_vkCreateBuffer create_buffer = nullptr;
  PFN_vkDestroyBuffer destroy_buffer = nullptr;
  PFN_vkGetBufferMemoryRequirements get_buffer_memory_requirements = nullptr;
  PFN_vkBindBufferMemory bind_buffer_memory = nullptr;
  PFN_vkMapMemory map_memory = nullptr;
  PFN_vkUnmapMemory unmap_memory = nullptr;
  PFN_vkInvalidateMappedMemoryRanges invalidate_mapped_memory_ranges = nullptr;
  PFN_vkCmdPipelineBarrier cmd_pipeline_barrier = nullptr;
  PFN_vkCmdCopyImageToBuffer cmd_copy_image_to_buffer = nullptr;
  PFN_vkQueueWaitIdle queue_wait_idle = nullptr;

 private:
  VulkanDevice() = default;

  VkPhysicalDeviceMemoryProperties memory_properties_{};
  PFN_vkGetPhysicalDeviceFormatProperties get_format_properties_ = nullptr;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
  PFN_vkDestroyCommandPool destroy_command_pool_ = nullptr;
  PFN_vkDestroyFence destroy_fence_ = nullptr;
  PFN_vkAllocateCommandBuffers allocate_command_buffers_ = nullptr;
  PFN_vkFreeCommandBuffers free_command_buffers_ = nullptr;
  PFN_vkBeginCommandBuffer begin_command_buffer_ = nullptr;
  PFN_vkEndCommandBuffer end_command_buffer_ = nullptr;
  PFN_vkQueueSubmit queue_submit_ = nullptr;
  PFN_vkWaitForFences wait_for_fences_ = nullptr;
  PFN_vkResetFences reset_fences_ = nullptr;
};

}  // namespace mesen::simxr
