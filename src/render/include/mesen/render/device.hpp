// The renderer's Vulkan 1.3 instance and device: optional Khronos validation with its messages
// collected (tests require none), the physical device device_choice.hpp picks, one graphics
// queue, the memory allocator, and a submit-and-wait for setup and readback work.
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
};

class Device {
 public:
  // Throws (VulkanError or std::runtime_error) naming what is missing and what to install.
  explicit Device(const DeviceOptions& options);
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
};

}  // namespace mesen::render
