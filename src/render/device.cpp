// Instance, validation messenger, physical device, logical device and queue (device.hpp).
#include "mesen/render/device.hpp"

#include "mesen/render/vk_check.hpp"

#include <cstring>
#include <stdexcept>

namespace mesen::render {
namespace {

constexpr const char* validation_layer = "VK_LAYER_KHRONOS_validation";

VKAPI_ATTR VkBool32 VKAPI_CALL keep_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                            VkDebugUtilsMessageTypeFlagsEXT,
                                            const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  auto* log = static_cast<Device::MessageLog*>(user);
  std::string line = (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) != 0 ? "error: " : "warning: ";
  if (data->pMessageIdName != nullptr) line += std::string(data->pMessageIdName) + ": ";
  line += data->pMessage != nullptr ? data->pMessage : "";
  const std::lock_guard lock(log->mutex);  // layers may call back from the driver's threads
  log->lines.push_back(std::move(line));
  return VK_FALSE;
}

VkDebugUtilsMessengerCreateInfoEXT keeping_messages(Device::MessageLog* log) {
  VkDebugUtilsMessengerCreateInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  info.pfnUserCallback = keep_message;
  info.pUserData = log;
  return info;
}

bool layer_present(const char* name) {
  uint32_t count = 0;
  vk_check(vkEnumerateInstanceLayerProperties(&count, nullptr), "vkEnumerateInstanceLayerProperties");
  std::vector<VkLayerProperties> layers(count);
  vk_check(vkEnumerateInstanceLayerProperties(&count, layers.data()), "vkEnumerateInstanceLayerProperties");
  for (const auto& l : layers)
    if (std::strcmp(l.layerName, name) == 0) return true;
  return false;
}

DeviceCandidate describe(VkPhysicalDevice device) {
  VkPhysicalDeviceProperties properties{};
  vkGetPhysicalDeviceProperties(device, &properties);
  DeviceCandidate c;
  c.name = properties.deviceName;
  c.type = properties.deviceType;
  c.api_version = properties.apiVersion;
  if (c.api_version >= VK_API_VERSION_1_3) {  // the 1.3 feature struct is only defined there
    VkPhysicalDeviceVulkan13Features features13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &features13};
    vkGetPhysicalDeviceFeatures2(device, &features);
    c.dynamic_rendering = features13.dynamicRendering == VK_TRUE;
    c.synchronization2 = features13.synchronization2 == VK_TRUE;
  }
  c.graphics_queue = graphics_queue_family(device) >= 0;
  return c;
}

}  // namespace

int graphics_queue_family(VkPhysicalDevice device) {
  uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
  for (uint32_t i = 0; i < count; ++i)
    if ((families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) != 0) return static_cast<int>(i);
  return -1;
}

InstanceRecipe::InstanceRecipe(const DeviceOptions& options)
    : app_name_(options.app_name), extension_names_(options.instance_extensions) {
  if (options.validation) {
    if (!layer_present(validation_layer))
      throw std::runtime_error(std::string(validation_layer) +
                               " is not installed (apt install vulkan-validationlayers), and validation was asked for");
    layers_.push_back(validation_layer);
    extension_names_.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  }
  for (const std::string& e : extension_names_) extensions_.push_back(e.c_str());
  app_.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO;
  info_.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO;
  app_.pApplicationName = app_name_.c_str();
  app_.pEngineName = "mesen";
  app_.apiVersion = VK_API_VERSION_1_3;
  info_.pApplicationInfo = &app_;
  info_.enabledLayerCount = static_cast<uint32_t>(layers_.size());
  info_.ppEnabledLayerNames = layers_.data();
  info_.enabledExtensionCount = static_cast<uint32_t>(extensions_.size());
  info_.ppEnabledExtensionNames = extensions_.data();
}

DeviceRecipe::DeviceRecipe(uint32_t queue_family, const std::vector<std::string>& extensions)
    : extension_names_(extensions) {
  for (const std::string& e : extension_names_) extensions_.push_back(e.c_str());
  queue_.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO;
  features11_.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES;
  features13_.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES;
  info_.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO;
  queue_.queueFamilyIndex = queue_family;
  queue_.queueCount = 1;
  queue_.pQueuePriorities = &priority_;
  features13_.dynamicRendering = VK_TRUE;
  features13_.synchronization2 = VK_TRUE;
  // Also required of every 1.3 device. The masked shadow caster (shaders/caster.frag) reads
  // only some of avatar.vert's outputs; without maintenance4 the validation layer warns about
  // the others (UNASSIGNED-CoreValidation-Shader-OutputNotConsumed), with it it does not.
  features13_.maintenance4 = VK_TRUE;
  // Multiview (stereo targets, gl_ViewIndex in the shaders) is core in Vulkan 1.1 and every
  // 1.1 device must support the feature (spec, "Feature Requirements"), so no check is needed.
  features11_.multiview = VK_TRUE;
  features13_.pNext = &features11_;
  info_.pNext = &features13_;
  info_.queueCreateInfoCount = 1;
  info_.pQueueCreateInfos = &queue_;
  info_.enabledExtensionCount = static_cast<uint32_t>(extensions_.size());
  info_.ppEnabledExtensionNames = extensions_.data();
}

Device::Device(const DeviceOptions& options) {
  const InstanceRecipe recipe(options);
  const VkDebugUtilsMessengerCreateInfoEXT messenger_info = keeping_messages(log_.get());
  VkInstanceCreateInfo instance_info = recipe.info();
  if (options.validation) instance_info.pNext = &messenger_info;  // also reports on vkCreateInstance
  vk_check(vkCreateInstance(&instance_info, nullptr, &instance_), "vkCreateInstance");
  try {
    if (options.validation) make_messenger();

    uint32_t count = 0;
    vk_check(vkEnumeratePhysicalDevices(instance_, &count, nullptr), "vkEnumeratePhysicalDevices");
    std::vector<VkPhysicalDevice> devices(count);
    vk_check(vkEnumeratePhysicalDevices(instance_, &count, devices.data()), "vkEnumeratePhysicalDevices");
    std::vector<DeviceCandidate> candidates;
    for (VkPhysicalDevice d : devices) candidates.push_back(describe(d));
    const DeviceChoice choice = choose_device(candidates, options.preference);
    if (choice.index < 0)
      throw std::runtime_error("no Vulkan device will do (" + choice.reason +
                               "); the renderer needs Vulkan 1.3 with dynamicRendering and synchronization2");
    physical_device_ = devices[static_cast<size_t>(choice.index)];
    vkGetPhysicalDeviceProperties(physical_device_, &properties_);
    queue_family_ = static_cast<uint32_t>(graphics_queue_family(physical_device_));

    const DeviceRecipe device_recipe(queue_family_, options.device_extensions);
    vk_check(vkCreateDevice(physical_device_, &device_recipe.info(), nullptr, &device_), "vkCreateDevice");
    vkGetDeviceQueue(device_, queue_family_, 0, &queue_);
    make_own_objects();
  } catch (...) {
    destroy();  // a constructor that throws gets no destructor call
    throw;
  }
}

Device::Device(const ExternalDevice& external) : owns_(false) {
  if (external.instance == VK_NULL_HANDLE || external.physical_device == VK_NULL_HANDLE ||
      external.device == VK_NULL_HANDLE)
    throw std::invalid_argument("render::Device on an outside device: its instance, physical device and device must not be null");
  const DeviceCandidate c = describe(external.physical_device);
  if (c.api_version < VK_API_VERSION_1_3 || !c.dynamic_rendering || !c.synchronization2)
    throw std::runtime_error("render::Device on an outside device: '" + c.name +
                             "' is not Vulkan 1.3 with dynamicRendering and synchronization2");
  uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(external.physical_device, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(external.physical_device, &count, families.data());
  if (external.queue_family >= count || (families[external.queue_family].queueFlags & VK_QUEUE_GRAPHICS_BIT) == 0 ||
      external.queue_index >= families[external.queue_family].queueCount)
    throw std::runtime_error("render::Device on an outside device: queue " + std::to_string(external.queue_index) +
                             " of family " + std::to_string(external.queue_family) + " is not a graphics queue of '" +
                             c.name + "'");
  instance_ = external.instance;
  physical_device_ = external.physical_device;
  device_ = external.device;
  queue_family_ = external.queue_family;
  vkGetPhysicalDeviceProperties(physical_device_, &properties_);
  vkGetDeviceQueue(device_, queue_family_, external.queue_index, &queue_);
  try {
    if (external.collect_validation) make_messenger();
    make_own_objects();
  } catch (...) {
    destroy();
    throw;
  }
}

void Device::make_messenger() {
  const VkDebugUtilsMessengerCreateInfoEXT info = keeping_messages(log_.get());
  const auto create_messenger =
      reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
  if (create_messenger == nullptr)
    throw std::runtime_error("vkCreateDebugUtilsMessengerEXT is missing (was the instance made with VK_EXT_debug_utils?)");
  vk_check(create_messenger(instance_, &info, nullptr, &messenger_), "vkCreateDebugUtilsMessengerEXT");
}

void Device::destroy_messenger() {
  if (messenger_ == VK_NULL_HANDLE) return;
  const auto destroy_messenger = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
      vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
  if (destroy_messenger != nullptr) destroy_messenger(instance_, messenger_, nullptr);
  messenger_ = VK_NULL_HANDLE;
}

void Device::make_own_objects() {
  allocator_ = std::make_unique<MemoryAllocator>(device_, physical_device_);
  VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool_info.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
  pool_info.queueFamilyIndex = queue_family_;
  VkCommandPool pool = VK_NULL_HANDLE;
  vk_check(vkCreateCommandPool(device_, &pool_info, nullptr, &pool), "vkCreateCommandPool (one-time work)");
  one_time_pool_ = UniqueCommandPool(device_, pool);
  VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence = VK_NULL_HANDLE;
  vk_check(vkCreateFence(device_, &fence_info, nullptr, &fence), "vkCreateFence (one-time work)");
  one_time_fence_ = UniqueFence(device_, fence);
}

Device::~Device() { destroy(); }

void Device::destroy() {
  if (device_ != VK_NULL_HANDLE) vkDeviceWaitIdle(device_);
  one_time_fence_.reset();
  one_time_pool_.reset();
  allocator_.reset();
  if (!owns_) {  // the maker's to destroy; the messenger is the Device's
    destroy_messenger();
    device_ = VK_NULL_HANDLE;
    instance_ = VK_NULL_HANDLE;
    return;
  }
  if (device_ != VK_NULL_HANDLE) vkDestroyDevice(device_, nullptr);
  device_ = VK_NULL_HANDLE;
  destroy_messenger();
  if (instance_ != VK_NULL_HANDLE) vkDestroyInstance(instance_, nullptr);
  instance_ = VK_NULL_HANDLE;
}

std::vector<std::string> Device::validation_messages() const {
  const std::lock_guard lock(log_->mutex);
  return log_->lines;
}

void Device::clear_validation_messages() {
  const std::lock_guard lock(log_->mutex);
  log_->lines.clear();
}

void Device::wait_idle() {
  // vkDeviceWaitIdle uses every queue of the device: externally synchronised as they are.
  const std::lock_guard lock(*queue_mutex_);
  vk_check(vkDeviceWaitIdle(device_), "vkDeviceWaitIdle");
}

VkResult Device::submit(const VkSubmitInfo2& submit, VkFence fence) {
  const std::lock_guard lock(*queue_mutex_);
  return vkQueueSubmit2(queue_, 1, &submit, fence);
}

void Device::submit_and_wait(const std::function<void(VkCommandBuffer)>& record) {
  VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  alloc.commandPool = one_time_pool_.get();
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  VkCommandBuffer commands = VK_NULL_HANDLE;
  vk_check(vkAllocateCommandBuffers(device_, &alloc, &commands), "vkAllocateCommandBuffers (one-time work)");
  struct FreeCommands {  // freed however this function leaves
    VkDevice device;
    VkCommandPool pool;
    VkCommandBuffer commands;
    ~FreeCommands() { vkFreeCommandBuffers(device, pool, 1, &commands); }
  } free_commands{device_, one_time_pool_.get(), commands};
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  vk_check(vkBeginCommandBuffer(commands, &begin), "vkBeginCommandBuffer (one-time work)");
  record(commands);
  vk_check(vkEndCommandBuffer(commands), "vkEndCommandBuffer (one-time work)");
  VkCommandBufferSubmitInfo command_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  command_info.commandBuffer = commands;
  VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &command_info;
  const VkFence fence = one_time_fence_.get();
  vk_check(this->submit(submit, fence), "vkQueueSubmit2 (one-time work)");
  vk_check(vkWaitForFences(device_, 1, &fence, VK_TRUE, UINT64_MAX), "vkWaitForFences (one-time work)");
  vk_check(vkResetFences(device_, 1, &fence), "vkResetFences (one-time work)");
}

}  // namespace mesen::render
