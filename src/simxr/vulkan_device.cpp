// The app's Vulkan device as the runtime uses it: functions through the app's proc-addr chain,
// the bound queue, and submit-and-wait jobs.
#include "vulkan_device.hpp"

#include <cstdint>
#include <vector>

namespace mesen::simxr {
namespace {

template <typename F>
bool load(PFN_vkGetInstanceProcAddr get_proc, VkInstance instance, const char* name, F& out, std::string& error) {
  out = reinterpret_cast<F>(get_proc(instance, name));
  if (out == nullptr) error = std::string("the app's Vulkan has no ") + name;
  return out != nullptr;
}

template <typename F>
bool load(PFN_vkGetDeviceProcAddr get_proc, VkDevice device, const char* name, F& out, std::string& error) {
  out = reinterpret_cast<F>(get_proc(device, name));
  if (out == nullptr) error = std::string("the app's Vulkan device has no ") + name;
  return out != nullptr;
}

}  // namespace

VkPhysicalDevice choose_physical_device(PFN_vkGetInstanceProcAddr get_proc, VkInstance instance, std::string& error) {
  PFN_vkEnumeratePhysicalDevices enumerate = nullptr;
  PFN_vkGetPhysicalDeviceProperties properties = nullptr;
  if (!load(get_proc, instance, "vkEnumeratePhysicalDevices", enumerate, error) ||
      !load(get_proc, instance, "vkGetPhysicalDeviceProperties", properties, error))
    return VK_NULL_HANDLE;
  uint32_t count = 0;
  if (enumerate(instance, &count, nullptr) != VK_SUCCESS || count == 0) {
    error = "the Vulkan instance has no physical device (is mesa-vulkan-drivers installed?)";
    return VK_NULL_HANDLE;
  }
  std::vector<VkPhysicalDevice> devices(count);
  if (enumerate(instance, &count, devices.data()) < 0) {
    error = "vkEnumeratePhysicalDevices failed";
    return VK_NULL_HANDLE;
  }
  for (VkPhysicalDevice d : devices) {
    VkPhysicalDeviceProperties p{};
    properties(d, &p);
    if (p.deviceType == VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU) return d;
  }
  return devices.front();
}

std::unique_ptr<VulkanDevice> VulkanDevice::open(const VulkanBindingInfo& binding, std::string& error) {
  std::unique_ptr<VulkanDevice> d(new VulkanDevice);
  d->device = binding.device;
  d->physical_device = binding.physical_device;
  const auto gip = binding.get_instance_proc_addr;
  const VkInstance instance = binding.instance;
  PFN_vkGetDeviceProcAddr gdp = nullptr;
  PFN_vkGetPhysicalDeviceMemoryProperties memory_properties = nullptr;
  PFN_vkGetPhysicalDeviceQueueFamilyProperties queue_families = nullptr;
  if (!load(gip, instance, "vkGetDeviceProcAddr", gdp, error) ||
      !load(gip, instance, "vkGetPhysicalDeviceMemoryProperties", memory_properties, error) ||
      !load(gip, instance, "vkGetPhysicalDeviceQueueFamilyProperties", queue_families, error) ||
      !load(gip, instance, "vkGetPhysicalDeviceFormatProperties", d->get_format_properties_, error))
    return nullptr;
  uint32_t family_count = 0;
  queue_families(binding.physical_device, &family_count, nullptr);
  std::vector<VkQueueFamilyProperties> families(family_count);
  queue_families(binding.physical_device, &family_count, families.data());
  if (binding.queue_family_index >= family_count ||
      binding.queue_index >= families[binding.queue_family_index].queueCount) {
    error = "the graphics binding names queue " + std::to_string(binding.queue_index) + " of family " +
            std::to_string(binding.queue_family_index) + ", which the physical device does not have";
    return nullptr;
  }
  memory_properties(binding.physical_device, &d->memory_properties_);

  const VkDevice dev = binding.device;
  PFN_vkGetDeviceQueue get_queue = nullptr;
  PFN_vkCreateCommandPool create_pool = nullptr;
  PFN_vkCreateFence create_fence = nullptr;
  const bool loaded =
      load(gdp, dev, "vkGetDeviceQueue", get_queue, error) && load(gdp, dev, "vkCreateCommandPool", create_pool, error) &&
      load(gdp, dev, "vkCreateFence", create_fence, error) &&
      load(gdp, dev, "vkDestroyCommandPool", d->destroy_command_pool_, error) &&
      load(gdp, dev, "vkDestroyFence", d->destroy_fence_, error) &&
      load(gdp, dev, "vkAllocateCommandBuffers", d->allocate_command_buffers_, error) &&
      load(gdp, dev, "vkFreeCommandBuffers", d->free_command_buffers_, error) &&
      load(gdp, dev, "vkBeginCommandBuffer", d->begin_command_buffer_, error) &&
      load(gdp, dev, "vkEndCommandBuffer", d->end_command_buffer_, error) &&
      load(gdp, dev, "vkQueueSubmit", d->queue_submit_, error) &&
      load(gdp, dev, "vkWaitForFences", d->wait_for_fences_, error) &&
      load(gdp, dev, "vkResetFences", d->reset_fences_, error) &&
      load(gdp, dev, "vkCreateImage", d->create_image, error) &&
      load(gdp, dev, "vkDestroyImage", d->destroy_image, error) &&
      load(gdp, dev, "vkGetImageMemoryRequirements", d->get_image_memory_requirements, error) &&
      load(gdp, dev, "vkAllocateMemory", d->allocate_memory, error) &&
      load(gdp, dev, "vkFreeMemory", d->free_memory, error) &&
      load(gdp, dev, "vkBindImageMemory", d->bind_image_memory, error) &&
      load(gdp, dev, "vkCreateBuffer", d->create_buffer, error) &&
      load(gdp, dev, "vkDestroyBuffer", d->destroy_buffer, error) &&
      load(gdp, dev, "vkGetBufferMemoryRequirements", d->get_buffer_memory_requirements, error) &&
      load(gdp, dev, "vkBindBufferMemory", d->bind_buffer_memory, error) &&
      load(gdp, dev, "vkMapMemory", d->map_memory, error) && load(gdp, dev, "vkUnmapMemory", d->unmap_memory, error) &&
      load(gdp, dev, "vkInvalidateMappedMemoryRanges", d->invalidate_mapped_memory_ranges, error) &&
      load(gdp, dev, "vkCmdPipelineBarrier", d->cmd_pipeline_barrier, error) &&
      load(gdp, dev, "vkCmdCopyImageToBuffer", d->cmd_copy_image_to_buffer, error) &&
      load(gdp, dev, "vkQueueWaitIdle", d->queue_wait_idle, error);
  if (!loaded) return nullptr;
  get_queue(dev, binding.queue_family_index, binding.queue_index, &d->queue);

  const VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO, nullptr,
                                          VK_COMMAND_POOL_CREATE_TRANSIENT_BIT, binding.queue_family_index};
  if (create_pool(dev, &pool_info, nullptr, &d->pool_) != VK_SUCCESS) {
    error = "vkCreateCommandPool failed on the app's device";
    return nullptr;
  }
  const VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO, nullptr, 0};
  if (create_fence(dev, &fence_info, nullptr, &d->fence_) != VK_SUCCESS) {
    error = "vkCreateFence failed on the app's device";
    return nullptr;
  }
  return d;
}

VulkanDevice::~VulkanDevice() {
  if (fence_ != VK_NULL_HANDLE) destroy_fence_(device, fence_, nullptr);
  if (pool_ != VK_NULL_HANDLE) destroy_command_pool_(device, pool_, nullptr);
}

VkResult VulkanDevice::run_commands(const std::function<void(VkCommandBuffer)>& record) {
  const VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO, nullptr, pool_,
                                          VK_COMMAND_BUFFER_LEVEL_PRIMARY, 1};
  VkCommandBuffer commands = VK_NULL_HANDLE;
  if (const VkResult r = allocate_command_buffers_(device, &alloc, &commands); r != VK_SUCCESS) return r;
  const VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO, nullptr,
                                       VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT, nullptr};
  VkResult result = begin_command_buffer_(commands, &begin);
  if (result == VK_SUCCESS) {
    record(commands);
    result = end_command_buffer_(commands);
  }
  if (result == VK_SUCCESS) {
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &commands;
    result = queue_submit_(queue, 1, &submit, fence_);
    if (result == VK_SUCCESS) {
      result = wait_for_fences_(device, 1, &fence_, VK_TRUE, UINT64_MAX);
      reset_fences_(device, 1, &fence_);
    }
  }
  free_command_buffers_(device, pool_, 1, &commands);
  return result;
}

int VulkanDevice::memory_type(uint32_t type_bits, VkMemoryPropertyFlags flags) const {
  for (uint32_t i = 0; i < memory_properties_.memoryTypeCount; ++i)
    if ((type_bits & (1u << i)) != 0 && (memory_properties_.memoryTypes[i].propertyFlags & flags) == flags)
      return static_cast<int>(i);
  return -1;
}

bool VulkanDevice::supports_format(VkFormat format, VkFormatFeatureFlags features) const {
  VkFormatProperties p{};
  get_format_properties_(physical_device, format, &p);
  return (p.optimalTilingFeatures & features) == features;
}

}  // namespace mesen::simxr
