// The Vulkan instance and device the headset wants, made through the runtime
// (XR_KHR_vulkan_enable2: xrCreateVulkanInstanceKHR and xrCreateVulkanDeviceKHR with the
// renderer's create infos inside), or by us with the extensions the runtime lists
// (XR_KHR_vulkan_enable), on the physical device the runtime names; the renderer's Device is
// built on them and the session bound to them.
#pragma once

#include <vulkan/vulkan.h>  // before openxr_platform.h
#include <openxr/openxr.h>
#include <openxr/openxr_platform.h>

#include <memory>

#include "mesen/render/device.hpp"
#include "mesen/xr/runtime.hpp"

namespace mesen::xr {

class VulkanBinding {
 public:
  // validation: the Khronos validation layer on, its messages kept by the Device. Throws
  // XrCallError, render::VulkanError or std::runtime_error naming the call and what is missing.
  VulkanBinding(const Runtime& runtime, bool validation);
  ~VulkanBinding();  // the Device first, then the device and instance made here
  VulkanBinding(const VulkanBinding&) = delete;
  VulkanBinding& operator=(const VulkanBinding&) = delete;

  render::Device& device() { return *device_; }
  // For XrSessionCreateInfo::next.
  const XrGraphicsBindingVulkanKHR& binding() const { return binding_; }

 private:
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDevice vk_device_ = VK_NULL_HANDLE;
  std::unique_ptr<render::Device> device_;
  XrGraphicsBindingVulkanKHR binding_{};  // its type set by the constructor
};

}  // namespace mesen::xr
