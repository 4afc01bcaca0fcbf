// The Vulkan test app (see vulkan_client.hpp).
#include "vulkan_client.hpp"

#include <cstring>
#include <stdexcept>

namespace mesen::simxr::test {
namespace {

VKAPI_ATTR VkBool32 VKAPI_CALL keep_message(VkDebugUtilsMessageSeverityFlagBitsEXT, VkDebugUtilsMessageTypeFlagsEXT,
                                            const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  static_cast<std::vector<std::string>*>(user)->emplace_back(data->pMessage != nullptr ? data->pMessage : "");
  return VK_FALSE;
}

template <typename F>
F instance_function(XrInstance instance, const char* name) {
  PFN_xrVoidFunction f = nullptr;
  if (XR_FAILED(xrGetInstanceProcAddr(instance, name, &f)) || f == nullptr)
    throw std::runtime_error(std::string("xrGetInstanceProcAddr ") + name + " failed");
  return reinterpret_cast<F>(f);
}

VkDebugUtilsMessengerCreateInfoEXT messenger_info(std::vector<std::string>* messages) {
  VkDebugUtilsMessengerCreateInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  info.pfnUserCallback = keep_message;
  info.pUserData = messages;
  return info;
}

}  // namespace

VulkanApp::VulkanApp(const Client& client, VulkanEnable how, bool ask_requirements) {
  const char* layers[] = {"VK_LAYER_KHRONOS_validation"};
  const char* extensions[] = {VK_EXT_DEBUG_UTILS_EXTENSION_NAME};
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "simxr_unit_tests";
  app.apiVersion = VK_API_VERSION_1_0;
  const VkDebugUtilsMessengerCreateInfoEXT messenger = messenger_info(&validation_messages);
  VkInstanceCreateInfo instance_info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  instance_info.pNext = &messenger;  // also reports on vkCreateInstance itself
  instance_info.pApplicationInfo = &app;
  instance_info.enabledLayerCount = 1;
  instance_info.ppEnabledLayerNames = layers;
  instance_info.enabledExtensionCount = 1;
  instance_info.ppEnabledExtensionNames = extensions;

  XrGraphicsRequirementsVulkanKHR requirements{XR_TYPE_GRAPHICS_REQUIREMENTS_VULKAN_KHR};
  VkResult vk = VK_ERROR_INITIALIZATION_FAILED;
  if (how == VulkanEnable::enable2) {
    const auto get_requirements = instance_function<PFN_xrGetVulkanGraphicsRequirements2KHR>(
        client.instance, "xrGetVulkanGraphicsRequirements2KHR");
    if (ask_requirements && XR_FAILED(get_requirements(client.instance, client.system, &requirements))) {
      error = "xrGetVulkanGraphicsRequirements2KHR failed";
      return;
    }
    XrVulkanInstanceCreateInfoKHR create{XR_TYPE_VULKAN_INSTANCE_CREATE_INFO_KHR};
    create.systemId = client.system;
    create.pfnGetInstanceProcAddr = vkGetInstanceProcAddr;
    create.vulkanCreateInfo = &instance_info;
    const auto create_instance =
        instance_function<PFN_xrCreateVulkanInstanceKHR>(client.instance, "xrCreateVulkanInstanceKHR");
    if (XR_FAILED(create_instance(client.instance, &create, &instance, &vk)) || vk != VK_SUCCESS) {
      error = "xrCreateVulkanInstanceKHR failed (VkResult " + std::to_string(vk) + ")";
      return;
    }
    XrVulkanGraphicsDeviceGetInfoKHR get_device{XR_TYPE_VULKAN_GRAPHICS_DEVICE_GET_INFO_KHR};
    get_device.systemId = client.system;
    get_device.vulkanInstance = instance;
    const auto get_physical =
        instance_function<PFN_xrGetVulkanGraphicsDevice2KHR>(client.instance, "xrGetVulkanGraphicsDevice2KHR");
    if (XR_FAILED(get_physical(client.instance, &get_device, &physical_device))) {
      error = "xrGetVulkanGraphicsDevice2KHR failed";
      return;
    }
  } else {
    const auto get_requirements = instance_function<PFN_xrGetVulkanGraphicsRequirementsKHR>(
        client.instance, "xrGetVulkanGraphicsRequirementsKHR");
    if (ask_requirements && XR_FAILED(get_requirements(client.instance, client.system, &requirements))) {
      error = "xrGetVulkanGraphicsRequirementsKHR failed";
      return;
    }
    if ((vk = vkCreateInstance(&instance_info, nullptr, &instance)) != VK_SUCCESS) {
      error = "vkCreateInstance failed (VkResult " + std::to_string(vk) + ")";
      return;
    }
    const auto get_physical =
        instance_function<PFN_xrGetVulkanGraphicsDeviceKHR>(client.instance, "xrGetVulkanGraphicsDeviceKHR");
    if (XR_FAILED(get_physical(client.instance, client.system, instance, &physical_device))) {
      error = "xrGetVulkanGraphicsDeviceKHR failed";
      return;
    }
  }
  const auto create_messenger = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
      vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
  if (create_messenger == nullptr || create_messenger(instance, &messenger, nullptr, &messenger_) != VK_SUCCESS) {
    error = "vkCreateDebugUtilsMessengerEXT failed (is vulkan-validationlayers installed?)";
    return;
  }

  uint32_t family_count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(physical_device, &family_count, nullptr);
  std::vector<VkQueueFamilyProperties> families(family_count);
  vkGetPhysicalDeviceQueueFamilyProperties(physical_device, &family_count, families.data());
  for (queue_family = 0; queue_family < family_count; ++queue_family)
    if (families[queue_family].queueFlags & VK_QUEUE_GRAPHICS_BIT) break;
  if (queue_family == family_count) {
    error = "the physical device has no graphics queue";
    return;
  }
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queue_info{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queue_info.queueFamilyIndex = queue_family;
  queue_info.queueCount = 1;
  queue_info.pQueuePriorities = &priority;
  VkDeviceCreateInfo device_info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  device_info.queueCreateInfoCount = 1;
  device_info.pQueueCreateInfos = &queue_info;
  if (how == VulkanEnable::enable2) {
    XrVulkanDeviceCreateInfoKHR create{XR_TYPE_VULKAN_DEVICE_CREATE_INFO_KHR};
    create.systemId = client.system;
    create.pfnGetInstanceProcAddr = vkGetInstanceProcAddr;
    create.vulkanPhysicalDevice = physical_device;
    create.vulkanCreateInfo = &device_info;
    const auto create_device = instance_function<PFN_xrCreateVulkanDeviceKHR>(client.instance, "xrCreateVulkanDeviceKHR");
    if (XR_FAILED(create_device(client.instance, &create, &device, &vk)) || vk != VK_SUCCESS) {
      error = "xrCreateVulkanDeviceKHR failed (VkResult " + std::to_string(vk) + ")";
      return;
    }
  } else if ((vk = vkCreateDevice(physical_device, &device_info, nullptr, &device)) != VK_SUCCESS) {
    error = "vkCreateDevice failed (VkResult " + std::to_string(vk) + ")";
    return;
  }
  vkGetDeviceQueue(device, queue_family, 0, &queue);
  VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool_info.queueFamilyIndex = queue_family;
  if (vkCreateCommandPool(device, &pool_info, nullptr, &pool_) != VK_SUCCESS) error = "vkCreateCommandPool failed";
}

VulkanApp::~VulkanApp() {
  if (pool_ != VK_NULL_HANDLE) vkDestroyCommandPool(device, pool_, nullptr);
  if (device != VK_NULL_HANDLE) vkDestroyDevice(device, nullptr);
  if (messenger_ != VK_NULL_HANDLE) {
    const auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
    destroy(instance, messenger_, nullptr);
  }
  if (instance != VK_NULL_HANDLE) vkDestroyInstance(instance, nullptr);
}

XrGraphicsBindingVulkanKHR VulkanApp::binding() const {
  XrGraphicsBindingVulkanKHR b{XR_TYPE_GRAPHICS_BINDING_VULKAN_KHR};
  b.instance = instance;
  b.physicalDevice = physical_device;
  b.device = device;
  b.queueFamilyIndex = queue_family;
  b.queueIndex = 0;
  return b;
}

void VulkanApp::clear_in_transfer_layout(VkImage image, const VkImageSubresourceRange& range,
                                         VkImageLayout attachment, VkPipelineStageFlags stage, VkAccessFlags access,
                                         const std::function<void(VkCommandBuffer)>& record) {
  VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  alloc.commandPool = pool_;
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  VkCommandBuffer commands = VK_NULL_HANDLE;
  if (vkAllocateCommandBuffers(device, &alloc, &commands) != VK_SUCCESS)
    throw std::runtime_error("vkAllocateCommandBuffers failed");
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  vkBeginCommandBuffer(commands, &begin);
  VkImageMemoryBarrier to_dst{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  to_dst.srcAccessMask = access;
  to_dst.dstAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  to_dst.oldLayout = attachment;
  to_dst.newLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
  to_dst.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  to_dst.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  to_dst.image = image;
  to_dst.subresourceRange = range;
  vkCmdPipelineBarrier(commands, stage, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 0, nullptr, 1, &to_dst);
  record(commands);
  VkImageMemoryBarrier back = to_dst;
  back.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  back.dstAccessMask = access;
  back.oldLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
  back.newLayout = attachment;
  vkCmdPipelineBarrier(commands, VK_PIPELINE_STAGE_TRANSFER_BIT, stage, 0, 0, nullptr, 0, nullptr, 1, &back);
  vkEndCommandBuffer(commands);
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &commands;
  vkQueueSubmit(queue, 1, &submit, VK_NULL_HANDLE);
  vkQueueWaitIdle(queue);
  vkFreeCommandBuffers(device, pool_, 1, &commands);
}

void VulkanApp::clear(VkImage image, uint32_t layer, VkClearColorValue colour) {
  const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, layer, 1};
  clear_in_transfer_layout(image, range, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                           VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT,
                           [&](VkCommandBuffer commands) {
                             vkCmdClearColorImage(commands, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &colour, 1,
                                                  &range);
                           });
}

void VulkanApp::clear_depth(VkImage image, uint32_t layer, VkFormat format, float depth) {
  const bool stencil = format == VK_FORMAT_D24_UNORM_S8_UINT || format == VK_FORMAT_D32_SFLOAT_S8_UINT;
  const VkImageAspectFlags aspects =
      stencil ? VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT : VkImageAspectFlags{VK_IMAGE_ASPECT_DEPTH_BIT};
  const VkImageSubresourceRange range{aspects, 0, 1, layer, 1};
  const VkClearDepthStencilValue value{depth, 0};
  clear_in_transfer_layout(image, range, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
                           VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT,
                           VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, [&](VkCommandBuffer commands) {
                             vkCmdClearDepthStencilImage(commands, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &value,
                                                         1, &range);
                           });
}

VulkanSession::VulkanSession(const Client& client, const VulkanApp& app) {
  const XrGraphicsBindingVulkanKHR binding = app.binding();
  XrSessionCreateInfo info{XR_TYPE_SESSION_CREATE_INFO};
  info.next = &binding;
  info.systemId = client.system;
  create_result = xrCreateSession(client.instance, &info, &session);
}

VulkanSession::~VulkanSession() {
  if (session != XR_NULL_HANDLE) (void)xrDestroySession(session);  // nothing to do if it fails
}

XrSwapchainCreateInfo plain_swapchain_info(uint32_t width, uint32_t height, int64_t format,
                                            XrSwapchainUsageFlags usage) {
  XrSwapchainCreateInfo info{XR_TYPE_SWAPCHAIN_CREATE_INFO};
  info.usageFlags = usage;
  info.format = format;
  info.sampleCount = 1;
  info.width = width;
  info.height = height;
  info.faceCount = 1;
  info.arraySize = 1;
  info.mipCount = 1;
  return info;
}

ClientSwapchain::ClientSwapchain(XrSession session, const XrSwapchainCreateInfo& info)
    : width(info.width), height(info.height) {
  create_result = xrCreateSwapchain(session, &info, &swapchain);
  if (XR_FAILED(create_result)) return;
  uint32_t count = 0;
  if (XR_FAILED(xrEnumerateSwapchainImages(swapchain, 0, &count, nullptr))) return;
  std::vector<XrSwapchainImageVulkanKHR> xr_images(count, {XR_TYPE_SWAPCHAIN_IMAGE_VULKAN_KHR});
  if (XR_FAILED(xrEnumerateSwapchainImages(swapchain, count, &count,
                                           reinterpret_cast<XrSwapchainImageBaseHeader*>(xr_images.data()))))
    return;
  for (const auto& image : xr_images) images.push_back(image.image);
}

ClientSwapchain::~ClientSwapchain() {
  if (swapchain != XR_NULL_HANDLE) (void)xrDestroySwapchain(swapchain);  // nothing to do if it fails
}

XrResult ClientSwapchain::draw(const std::function<void(VkImage)>& fill) {
  uint32_t index = 0;
  if (const XrResult r = xrAcquireSwapchainImage(swapchain, nullptr, &index); XR_FAILED(r)) return r;
  XrSwapchainImageWaitInfo wait{XR_TYPE_SWAPCHAIN_IMAGE_WAIT_INFO};
  wait.timeout = XR_INFINITE_DURATION;
  if (const XrResult r = xrWaitSwapchainImage(swapchain, &wait); XR_FAILED(r)) return r;
  fill(images.at(index));
  return xrReleaseSwapchainImage(swapchain, nullptr);
}

// TRANSFER_DST: VulkanApp::clear and clear_depth fill the images by clearing, a transfer.
ColourSwapchain::ColourSwapchain(XrSession session, uint32_t width_px, uint32_t height_px, int64_t format)
    : ClientSwapchain(session, plain_swapchain_info(width_px, height_px, format,
                                                     XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT |
                                                         XR_SWAPCHAIN_USAGE_TRANSFER_DST_BIT)) {}

XrResult ColourSwapchain::draw(VulkanApp& app, VkClearColorValue colour) {
  return ClientSwapchain::draw([&](VkImage image) { app.clear(image, 0, colour); });
}

DepthSwapchain::DepthSwapchain(XrSession session, uint32_t width_px, uint32_t height_px, int64_t depth_format)
    : ClientSwapchain(session, plain_swapchain_info(width_px, height_px, depth_format,
                                                     XR_SWAPCHAIN_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT |
                                                         XR_SWAPCHAIN_USAGE_TRANSFER_DST_BIT)),
      format(static_cast<VkFormat>(depth_format)) {}

XrResult DepthSwapchain::draw(VulkanApp& app, float depth) {
  return ClientSwapchain::draw([&](VkImage image) { app.clear_depth(image, 0, format, depth); });
}

}  // namespace mesen::simxr::test
