#include "mesen/xr/vulkan_binding.hpp"

#include <sstream>
#include <string>
#include <vector>

#include "mesen/render/vk_check.hpp"
#include "mesen/xr/xr_result.hpp"

namespace mesen::xr {
namespace {

// XR_KHR_vulkan_enable's lists are one string of names separated by spaces.
std::vector<std::string> split_names(const std::string& names) {
  std::vector<std::string> out;
  std::istringstream in(names);
  for (std::string name; in >> name;) out.push_back(name);
  return out;
}

template <typename F>
std::string list_from(const Runtime& runtime, const char* name) {
  const auto get = reinterpret_cast<F>(runtime.function(name));
  uint32_t size = 0;
  check(get(runtime.instance(), runtime.system(), 0, &size, nullptr), name);
  std::string text(size, '\0');
  check(get(runtime.instance(), runtime.system(), size, &size, text.data()), name);
  if (!text.empty() && text.back() == '\0') text.pop_back();
  return text;
}

std::string version_text(XrVersion v) {
  return std::to_string(XR_VERSION_MAJOR(v)) + "." + std::to_string(XR_VERSION_MINOR(v));
}

// The runtime's lowest Vulkan must not be above the renderer's 1.3 (a maximum below 1.3 only
// says what the runtime was tested with; Vulkan is backward compatible).
void check_requirements(XrVersion min_version) {
  if (XR_VERSION_MAJOR(min_version) > 1 || (XR_VERSION_MAJOR(min_version) == 1 && XR_VERSION_MINOR(min_version) > 3))
    throw std::runtime_error("the OpenXR runtime needs Vulkan " + version_text(min_version) +
                             " or later, and the renderer is Vulkan 1.3");
}

}  // namespace

VulkanBinding::VulkanBinding(const Runtime& runtime, bool validation) {
  binding_.type = XR_TYPE_GRAPHICS_BINDING_VULKAN_KHR;
  render::DeviceOptions options;
  options.app_name = "mesen participant";
  options.validation = validation;
  VkPhysicalDevice physical = VK_NULL_HANDLE;
  try {
    if (runtime.vulkan() == VulkanExtension::enable2) {
      XrGraphicsRequirementsVulkan2KHR req{XR_TYPE_GRAPHICS_REQUIREMENTS_VULKAN2_KHR};
      check(reinterpret_cast<PFN_xrGetVulkanGraphicsRequirements2KHR>(runtime.function("xrGetVulkanGraphicsRequirements2KHR"))(
                runtime.instance(), runtime.system(), &req),
            "xrGetVulkanGraphicsRequirements2KHR");
      check_requirements(req.minApiVersionSupported);
      const render::InstanceRecipe recipe(options);
      XrVulkanInstanceCreateInfoKHR instance_info{XR_TYPE_VULKAN_INSTANCE_CREATE_INFO_KHR};
      instance_info.systemId = runtime.system();
      instance_info.pfnGetInstanceProcAddr = &vkGetInstanceProcAddr;
      instance_info.vulkanCreateInfo = &recipe.info();
      VkResult vk = VK_SUCCESS;
      check(reinterpret_cast<PFN_xrCreateVulkanInstanceKHR>(runtime.function("xrCreateVulkanInstanceKHR"))(
                runtime.instance(), &instance_info, &instance_, &vk),
            "xrCreateVulkanInstanceKHR");
      render::vk_check(vk, "vkCreateInstance (through xrCreateVulkanInstanceKHR)");
      XrVulkanGraphicsDeviceGetInfoKHR device_get{XR_TYPE_VULKAN_GRAPHICS_DEVICE_GET_INFO_KHR};
      device_get.systemId = runtime.system();
      device_get.vulkanInstance = instance_;
      check(reinterpret_cast<PFN_xrGetVulkanGraphicsDevice2KHR>(runtime.function("xrGetVulkanGraphicsDevice2KHR"))(
                runtime.instance(), &device_get, &physical),
            "xrGetVulkanGraphicsDevice2KHR");
      const int family = render::graphics_queue_family(physical);
      if (family < 0) throw std::runtime_error("the headset's Vulkan device has no graphics queue");
      const render::DeviceRecipe device_recipe(uint32_t(family), {});
      XrVulkanDeviceCreateInfoKHR device_info{XR_TYPE_VULKAN_DEVICE_CREATE_INFO_KHR};
      device_info.systemId = runtime.system();
      device_info.pfnGetInstanceProcAddr = &vkGetInstanceProcAddr;
      device_info.vulkanPhysicalDevice = physical;
      device_info.vulkanCreateInfo = &device_recipe.info();
      check(reinterpret_cast<PFN_xrCreateVulkanDeviceKHR>(runtime.function("xrCreateVulkanDeviceKHR"))(
                runtime.instance(), &device_info, &vk_device_, &vk),
            "xrCreateVulkanDeviceKHR");
      render::vk_check(vk, "vkCreateDevice (through xrCreateVulkanDeviceKHR)");
      binding_.queueFamilyIndex = uint32_t(family);
    } else {
      XrGraphicsRequirementsVulkanKHR req{XR_TYPE_GRAPHICS_REQUIREMENTS_VULKAN_KHR};
      check(reinterpret_cast<PFN_xrGetVulkanGraphicsRequirementsKHR>(runtime.function("xrGetVulkanGraphicsRequirementsKHR"))(
                runtime.instance(), runtime.system(), &req),
            "xrGetVulkanGraphicsRequirementsKHR");
      check_requirements(req.minApiVersionSupported);
      options.instance_extensions = split_names(
          list_from<PFN_xrGetVulkanInstanceExtensionsKHR>(runtime, "xrGetVulkanInstanceExtensionsKHR"));
      options.device_extensions =
          split_names(list_from<PFN_xrGetVulkanDeviceExtensionsKHR>(runtime, "xrGetVulkanDeviceExtensionsKHR"));
      const render::InstanceRecipe recipe(options);
      render::vk_check(vkCreateInstance(&recipe.info(), nullptr, &instance_), "vkCreateInstance");
      check(reinterpret_cast<PFN_xrGetVulkanGraphicsDeviceKHR>(runtime.function("xrGetVulkanGraphicsDeviceKHR"))(
                runtime.instance(), runtime.system(), instance_, &physical),
            "xrGetVulkanGraphicsDeviceKHR");
      const int family = render::graphics_queue_family(physical);
      if (family < 0) throw std::runtime_error("the headset's Vulkan device has no graphics queue");
      const render::DeviceRecipe device_recipe(uint32_t(family), options.device_extensions);
      render::vk_check(vkCreateDevice(physical, &device_recipe.info(), nullptr, &vk_device_), "vkCreateDevice");
      binding_.queueFamilyIndex = uint32_t(family);
    }
    render::ExternalDevice external;
    external.instance = instance_;
    external.physical_device = physical;
    external.device = vk_device_;
    external.queue_family = binding_.queueFamilyIndex;
    external.queue_index = 0;
    external.collect_validation = validation;
    device_ = std::make_unique<render::Device>(external);
  } catch (...) {
    if (vk_device_ != VK_NULL_HANDLE) vkDestroyDevice(vk_device_, nullptr);
    if (instance_ != VK_NULL_HANDLE) vkDestroyInstance(instance_, nullptr);
    throw;
  }
  binding_.instance = instance_;
  binding_.physicalDevice = physical;
  binding_.device = vk_device_;
  binding_.queueIndex = 0;
}

VulkanBinding::~VulkanBinding() {
  device_.reset();
  if (vk_device_ != VK_NULL_HANDLE) vkDestroyDevice(vk_device_, nullptr);
  if (instance_ != VK_NULL_HANDLE) vkDestroyInstance(instance_, nullptr);
}

}  // namespace mesen::xr
