// The renderer's Vulkan 1.3 instance and device: optional Khronos validation with its messages
// collected (tests require none), the physical device device_choice.hpp picks, one graphics
// queue, the memory allocator, and a submit-and-wait for setup and readback work. Or the same on
// an instance and device that someone else made (an OpenXR runtime through
// XR_KHR_vulkan_enable2, an app with a window), which the Device uses and never destroys; the
// create infos they need come from InstanceRecipe and DeviceRecipe.
//
// The queue is shared: every submission of the renderer goes through Device::submit, which holds
// queue_mutex(); whoever else submits to the same queue (an OpenXR runtime inside xrEndFrame,
// xrWaitSwapchainImage and xrReleaseSwapchainImage when it composites on the app's queue, a
// window's vkQueuePresentKHR) takes the same lock around those calls (Vulkan: "access to a
// VkQueue must be externally synchronized").
#pragma once

#include "mesen/render/device_choice.hpp"
#include "mesen/render/handles.hpp"
#include "mesen/render/memory.hpp"

#include <vulkan/vulkan.h>

#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace mesen::render {

struct DeviceOptions {
  std::string app_name = "mesen";
  DevicePreference preference = DevicePreference::discrete_gpu;
  // VK_LAYER_KHRONOS_validation and a debug-utils messenger that keeps warnings and errors.
  bool validation = false;
  // Beside the renderer's own: a window's surface extensions (glfwGetRequiredInstanceExtensions)
  // and VK_KHR_swapchain, for example.
  std::vector<std::string> instance_extensions;
  std::vector<std::string> device_extensions;
};

// The VkInstanceCreateInfo the renderer needs (Vulkan 1.3; validation and debug utils when asked;
// the options' extra extensions), for whoever makes the instance: the Device itself, or
// xrCreateVulkanInstanceKHR's vulkanCreateInfo. It points into itself: keep it alive and in place
// while the create info is used.
class InstanceRecipe {
 public:
  explicit InstanceRecipe(const DeviceOptions& options);  // throws when validation is asked for and not installed
  InstanceRecipe(const InstanceRecipe&) = delete;
  InstanceRecipe& operator=(const InstanceRecipe&) = delete;
  const VkInstanceCreateInfo& info() const { return info_; }

 private:
  std::string app_name_;
  std::vector<std::string> extension_names_;
  std::vector<const char*> layers_, extensions_;
  VkApplicationInfo app_{};  // sType set by the constructor
  VkInstanceCreateInfo info_{};  // sType set by the constructor
};

// The VkDeviceCreateInfo the renderer needs on one queue of queue_family: dynamicRendering,
// synchronization2, maintenance4 (1.3), multiview (1.1), and the extra extensions; for the
// Device itself or xrCreateVulkanDeviceKHR's vulkanCreateInfo. Points into itself, as above.
class DeviceRecipe {
 public:
  DeviceRecipe(uint32_t queue_family, const std::vector<std::string>& extensions);
  DeviceRecipe(const DeviceRecipe&) = delete;
  DeviceRecipe& operator=(const DeviceRecipe&) = delete;
  const VkDeviceCreateInfo& info() const { return info_; }

 private:
  float priority_ = 1.0f;
  std::vector<std::string> extension_names_;
  std::vector<const char*> extensions_;
  VkDeviceQueueCreateInfo queue_{};  // sType set by the constructor
  VkPhysicalDeviceVulkan11Features features11_{};  // sType set by the constructor
  VkPhysicalDeviceVulkan13Features features13_{};  // sType set by the constructor
  VkDeviceCreateInfo info_{};  // sType set by the constructor
};

// The first queue family with graphics, or -1.
int graphics_queue_family(VkPhysicalDevice device);

// An instance and device made elsewhere, from InstanceRecipe's and DeviceRecipe's create infos
// (or infos that contain them). They must outlive the Device built on them.
struct ExternalDevice {
  VkInstance instance = VK_NULL_HANDLE;
  VkPhysicalDevice physical_device = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  uint32_t queue_family = 0;
  uint32_t queue_index = 0;
  // The Device then keeps the validation layer's messages (validation_messages()): the instance
  // must have been made with VK_EXT_debug_utils (InstanceRecipe with validation asks for it).
  bool collect_validation = false;
};

class Device {
 public:
  // Throws (VulkanError or std::runtime_error) naming what is missing and what to install.
  explicit Device(const DeviceOptions& options);
  // Uses what someone else made, and destroys none of it (only what the Device makes on it: the
  // allocator's memory, its command pool and fence). Throws when a handle is null or the
  // physical device is not Vulkan 1.3 with a graphics queue at queue_family. Validation messages
  // are kept only when external.collect_validation says so.
  explicit Device(const ExternalDevice& external);
  ~Device();
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;

  VkInstance instance() const { return instance_; }
  VkPhysicalDevice physical_device() const { return physical_device_; }
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  uint32_t queue_family() const { return queue_family_; }
  const VkPhysicalDeviceProperties& properties() const { return properties_; }
  std::string name() const { return properties_.deviceName; }
  // A CPU rasteriser (lavapipe): the commands' default quality is then `fast` (quality.hpp).
  bool is_software() const { return properties_.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU; }
  MemoryAllocator& allocator() { return *allocator_; }

  // Validation warnings and errors so far, one line each ("error: VUID-…: …"); empty without
  // validation.
  std::vector<std::string> validation_messages() const;
  void clear_validation_messages();

  // Records a one-time command buffer, submits it to the queue and waits for it to finish.
  void submit_and_wait(const std::function<void(VkCommandBuffer)>& record);
  void wait_idle();
  // vkQueueSubmit2 on the queue under queue_mutex(); the result as the call gives it.
  VkResult submit(const VkSubmitInfo2& submit, VkFence fence);
  // Held around every use of the queue by the renderer; take it around anyone else's.
  std::mutex& queue_mutex() const { return *queue_mutex_; }
  // False when built on an ExternalDevice.
  bool owns_device() const { return owns_; }

  struct MessageLog {
    mutable std::mutex mutex;
    std::vector<std::string> lines;
  };

 private:
  void destroy();  // in reverse order of making; safe on a half-made Device

  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  std::unique_ptr<MessageLog> log_ = std::make_unique<MessageLog>();
  VkPhysicalDevice physical_device_ = VK_NULL_HANDLE;
  VkPhysicalDeviceProperties properties_{};
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t queue_family_ = 0;
  // Made from device_ and destroyed (in reverse order) before it, in ~Device.
  std::unique_ptr<MemoryAllocator> allocator_;
  UniqueCommandPool one_time_pool_;
  UniqueFence one_time_fence_;
  std::unique_ptr<std::mutex> queue_mutex_ = std::make_unique<std::mutex>();
  bool owns_ = true;

  void make_own_objects();  // the allocator, the one-time pool and fence
  void make_messenger();    // validation messages into log_
  void destroy_messenger();
};

}  // namespace mesen::render
