// render::Device on an instance and device made outside it, as an OpenXR runtime makes them
// (xrCreateVulkanInstanceKHR / xrCreateVulkanDeviceKHR from InstanceRecipe's and DeviceRecipe's
// create infos): the renderer draws on it the same picture as on its own device, and leaves the
// maker's instance and device alive when it goes.
#include "mesen/render/device.hpp"
#include "mesen/render/offscreen_target.hpp"
#include "mesen/render/renderer.hpp"
#include "test_scenes.hpp"

#include <gtest/gtest.h>

#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace mesen::render::test {
namespace {

VKAPI_ATTR VkBool32 VKAPI_CALL keep(VkDebugUtilsMessageSeverityFlagBitsEXT, VkDebugUtilsMessageTypeFlagsEXT,
                                    const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  static std::mutex mutex;
  const std::lock_guard lock(mutex);
  static_cast<std::vector<std::string>*>(user)->push_back(data->pMessage ? data->pMessage : "");
  return VK_FALSE;
}

// What the maker (the runtime, in the show) holds: its own instance with a messenger, lavapipe,
// and a device made from the renderer's recipe.
struct OutsideMaker {
  VkInstance instance = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
  VkPhysicalDevice physical = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  uint32_t family = 0;
  std::vector<std::string> messages;

  OutsideMaker() {
    DeviceOptions options;
    options.validation = true;
    const InstanceRecipe recipe(options);
    if (vkCreateInstance(&recipe.info(), nullptr, &instance) != VK_SUCCESS) throw std::runtime_error("vkCreateInstance");
    VkDebugUtilsMessengerCreateInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT;
    info.pfnUserCallback = keep;
    info.pUserData = &messages;
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
    create(instance, &info, nullptr, &messenger);
    uint32_t count = 0;
    vkEnumeratePhysicalDevices(instance, &count, nullptr);
    std::vector<VkPhysicalDevice> devices(count);
    vkEnumeratePhysicalDevices(instance, &count, devices.data());
    for (VkPhysicalDevice d : devices) {
      VkPhysicalDeviceProperties p{};
      vkGetPhysicalDeviceProperties(d, &p);
      if (p.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU) physical = d;
    }
    if (physical == VK_NULL_HANDLE) throw std::runtime_error("no lavapipe");
    family = uint32_t(graphics_queue_family(physical));
    const DeviceRecipe device_recipe(family, {});
    if (vkCreateDevice(physical, &device_recipe.info(), nullptr, &device) != VK_SUCCESS)
      throw std::runtime_error("vkCreateDevice");
  }
  ~OutsideMaker() {
    vkDestroyDevice(device, nullptr);
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
    destroy(instance, messenger, nullptr);
    vkDestroyInstance(instance, nullptr);
  }
  ExternalDevice external() const { return {instance, physical, device, family, 0}; }
};

RgbaImage boxes(Device& device) {
  Renderer renderer(device);
  renderer.set_scene(boxes_on_ground_scene());
  const OffscreenTarget target(device, {160, 90, VK_SAMPLE_COUNT_4_BIT});
  const ViewTarget view{front_view(160.0f / 90.0f), &target};
  EXPECT_EQ(renderer.render({&view, 1}), VK_SUCCESS) << renderer.last_error();
  EXPECT_EQ(renderer.finish(), VK_SUCCESS) << renderer.last_error();
  return read_rgba8(device, target);
}

TEST(ExternalDevice, DrawsTheSamePictureAsItsOwnDeviceAndLeavesTheMakersAlive) {
  OutsideMaker maker;
  RgbaImage outside;
  {
    Device device(maker.external());
    EXPECT_FALSE(device.owns_device());
    EXPECT_EQ(device.device(), maker.device);
    EXPECT_NE(device.name().find("llvmpipe"), std::string::npos);
    outside = boxes(device);
  }
  // The maker's device still works after the renderer and its Device have gone.
  VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence = VK_NULL_HANDLE;
  ASSERT_EQ(vkCreateFence(maker.device, &fence_info, nullptr, &fence), VK_SUCCESS);
  vkDestroyFence(maker.device, fence, nullptr);
  EXPECT_EQ(vkDeviceWaitIdle(maker.device), VK_SUCCESS);

  DeviceOptions own_options;
  own_options.preference = DevicePreference::software_only;
  Device own(own_options);
  EXPECT_TRUE(own.owns_device());
  const RgbaImage mine = boxes(own);
  ASSERT_EQ(outside.rgba.size(), mine.rgba.size());
  EXPECT_TRUE(outside.rgba == mine.rgba) << "the outside device drew another picture";
  std::string all;
  for (const std::string& m : maker.messages) all += "\n  " + m;
  EXPECT_TRUE(maker.messages.empty()) << "validation messages on the maker's instance:" << all;
}

TEST(ExternalDevice, RefusesNullHandlesAndANonGraphicsQueue) {
  EXPECT_THROW(Device(ExternalDevice{}), std::invalid_argument);
  OutsideMaker maker;
  ExternalDevice bad = maker.external();
  bad.queue_family = 99;
  try {
    Device device(bad);
    ADD_FAILURE() << "queue family 99 was taken";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("family 99"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mesen::render::test
