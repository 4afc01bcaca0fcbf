// XR_KHR_vulkan_enable2 and XR_KHR_vulkan_enable: the app's Vulkan instance and device are made
// (or checked) here, the physical device chosen, and a session's graphics binding opened. The
// runtime needs no Vulkan extensions of its own: it renders nothing and shares the app's device.
#include <cstdio>
#include <cstring>

#include "api.hpp"

namespace mesen::simxr {
namespace {

XrResult check_system(XrInstance instance, XrSystemId system) {
  if (!valid(instance)) return XR_ERROR_HANDLE_INVALID;
  if (system != hmd_system_id) return XR_ERROR_SYSTEM_INVALID;
  return XR_SUCCESS;
}

PFN_vkGetInstanceProcAddr proc_addr_for(const XrInstance_T& instance) {
  return instance.vulkan.get_instance_proc_addr != nullptr ? instance.vulkan.get_instance_proc_addr
                                                            : vkGetInstanceProcAddr;
}

XrResult choose_device(XrInstance_T& instance, VkInstance vk_instance, VkPhysicalDevice* physical_device) {
  std::string error;
  const VkPhysicalDevice chosen = choose_physical_device(proc_addr_for(instance), vk_instance, error);
  if (chosen == VK_NULL_HANDLE) {
    std::fprintf(stderr, "mesen simxr: %s\n", error.c_str());
    return XR_ERROR_RUNTIME_FAILURE;
  }
  instance.vulkan.physical_device = chosen;
  instance.vulkan.instance = vk_instance;
  *physical_device = chosen;
  return XR_SUCCESS;
}

}  // namespace

XrResult get_vulkan_graphics_requirements(XrInstance instance, XrSystemId system,
                                          XrGraphicsRequirementsVulkanKHR* requirements) {
  std::lock_guard lock(registry().mutex);
  if (const XrResult r = check_system(instance, system); r != XR_SUCCESS) return r;
  // XR_TYPE_GRAPHICS_REQUIREMENTS_VULKAN2_KHR is the same value (enable2 aliases the struct).
  if (requirements == nullptr || requirements->type != XR_TYPE_GRAPHICS_REQUIREMENTS_VULKAN_KHR)
    return XR_ERROR_VALIDATION_FAILURE;
  requirements->minApiVersionSupported = XR_MAKE_VERSION(1, 0, 0);
  requirements->maxApiVersionSupported = XR_MAKE_VERSION(1, 3, 0);
  instance->vulkan.requirements_queried = true;
  return XR_SUCCESS;
}

XrResult create_vulkan_instance(XrInstance instance, const XrVulkanInstanceCreateInfoKHR* info,
                                VkInstance* vulkan_instance, VkResult* vulkan_result) {
  std::lock_guard lock(registry().mutex);
  if (!valid(instance)) return XR_ERROR_HANDLE_INVALID;
  if (info == nullptr || vulkan_instance == nullptr || vulkan_result == nullptr ||
      info->type != XR_TYPE_VULKAN_INSTANCE_CREATE_INFO_KHR || info->createFlags != 0 ||
      info->pfnGetInstanceProcAddr == nullptr || info->vulkanCreateInfo == nullptr)
    return XR_ERROR_VALIDATION_FAILURE;
  if (info->systemId != hmd_system_id) return XR_ERROR_SYSTEM_INVALID;
  const auto create = reinterpret_cast<PFN_vkCreateInstance>(info->pfnGetInstanceProcAddr(nullptr, "vkCreateInstance"));
  if (create == nullptr) return XR_ERROR_RUNTIME_FAILURE;
  // The app's own create info as it is: this runtime asks for no instance extensions.
  *vulkan_result = create(info->vulkanCreateInfo, info->vulkanAllocator, vulkan_instance);
  if (*vulkan_result == VK_SUCCESS) instance->vulkan.get_instance_proc_addr = info->pfnGetInstanceProcAddr;
  return XR_SUCCESS;
}

XrResult get_vulkan_graphics_device2(XrInstance instance, const XrVulkanGraphicsDeviceGetInfoKHR* info,
                                     VkPhysicalDevice* physical_device) {
  std::lock_guard lock(registry().mutex);
  if (!valid(instance)) return XR_ERROR_HANDLE_INVALID;
  if (info == nullptr || physical_device == nullptr || info->type != XR_TYPE_VULKAN_GRAPHICS_DEVICE_GET_INFO_KHR ||
      info->vulkanInstance == VK_NULL_HANDLE)
    return XR_ERROR_VALIDATION_FAILURE;
  if (info->systemId != hmd_system_id) return XR_ERROR_SYSTEM_INVALID;
  return choose_device(*instance, info->vulkanInstance, physical_device);
}

XrResult get_vulkan_graphics_device(XrInstance instance, XrSystemId system, VkInstance vk_instance,
                                    VkPhysicalDevice* physical_device) {
  std::lock_guard lock(registry().mutex);
  if (const XrResult r = check_system(instance, system); r != XR_SUCCESS) return r;
  if (vk_instance == VK_NULL_HANDLE || physical_device == nullptr) return XR_ERROR_VALIDATION_FAILURE;
  return choose_device(*instance, vk_instance, physical_device);
}

XrResult create_vulkan_device(XrInstance instance, const XrVulkanDeviceCreateInfoKHR* info, VkDevice* vulkan_device,
                              VkResult* vulkan_result) {
  std::lock_guard lock(registry().mutex);
  if (!valid(instance)) return XR_ERROR_HANDLE_INVALID;
  if (info == nullptr || vulkan_device == nullptr || vulkan_result == nullptr ||
      info->type != XR_TYPE_VULKAN_DEVICE_CREATE_INFO_KHR || info->createFlags != 0 ||
      info->pfnGetInstanceProcAddr == nullptr || info->vulkanCreateInfo == nullptr)
    return XR_ERROR_VALIDATION_FAILURE;
  if (info->systemId != hmd_system_id) return XR_ERROR_SYSTEM_INVALID;
  // The device must be made on the physical device this runtime handed out.
  if (instance->vulkan.physical_device == VK_NULL_HANDLE) return XR_ERROR_CALL_ORDER_INVALID;
  if (info->vulkanPhysicalDevice != instance->vulkan.physical_device) return XR_ERROR_VALIDATION_FAILURE;
  const auto create = reinterpret_cast<PFN_vkCreateDevice>(
      info->pfnGetInstanceProcAddr(instance->vulkan.instance, "vkCreateDevice"));
  if (create == nullptr) return XR_ERROR_RUNTIME_FAILURE;
  *vulkan_result = create(info->vulkanPhysicalDevice, info->vulkanCreateInfo, info->vulkanAllocator, vulkan_device);
  return XR_SUCCESS;
}

// XR_KHR_vulkan_enable: the extensions this runtime needs, as one space-separated string (none).
XrResult get_vulkan_instance_extensions(XrInstance instance, XrSystemId system, uint32_t capacity, uint32_t* count,
                                        char* buffer) {
  std::lock_guard lock(registry().mutex);
  if (const XrResult r = check_system(instance, system); r != XR_SUCCESS) return r;
  return fill_string(capacity, count, buffer, "");
}

XrResult get_vulkan_device_extensions(XrInstance instance, XrSystemId system, uint32_t capacity, uint32_t* count,
                                      char* buffer) {
  std::lock_guard lock(registry().mutex);
  if (const XrResult r = check_system(instance, system); r != XR_SUCCESS) return r;
  return fill_string(capacity, count, buffer, "");
}

XrResult open_graphics_binding(XrInstance_T& instance, const XrSessionCreateInfo& info,
                               std::unique_ptr<VulkanDevice>& device) {
  const XrGraphicsBindingVulkanKHR* binding = nullptr;
  for (auto* next = static_cast<const XrBaseInStructure*>(info.next); next != nullptr; next = next->next)
    if (next->type == XR_TYPE_GRAPHICS_BINDING_VULKAN_KHR) binding = reinterpret_cast<const XrGraphicsBindingVulkanKHR*>(next);
  if (binding == nullptr) return instance.headless ? XR_SUCCESS : XR_ERROR_GRAPHICS_DEVICE_INVALID;
  if (!instance.vulkan_enabled) return XR_ERROR_GRAPHICS_DEVICE_INVALID;
  if (!instance.vulkan.requirements_queried) return XR_ERROR_GRAPHICS_REQUIREMENTS_CALL_MISSING;
  if (binding->instance == VK_NULL_HANDLE || binding->device == VK_NULL_HANDLE ||
      binding->physicalDevice != instance.vulkan.physical_device)
    return XR_ERROR_GRAPHICS_DEVICE_INVALID;
  std::string error;
  device = VulkanDevice::open({proc_addr_for(instance), binding->instance, binding->physicalDevice, binding->device,
                               binding->queueFamilyIndex, binding->queueIndex},
                              error);
  if (device == nullptr) {
    std::fprintf(stderr, "mesen simxr: %s\n", error.c_str());
    return XR_ERROR_GRAPHICS_DEVICE_INVALID;
  }
  return XR_SUCCESS;
}

}  // namespace mesen::simxr
