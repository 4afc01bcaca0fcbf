// XR_KHR_vulkan_enable2 and XR_KHR_vulkan_enable through the loader: the app's Vulkan instance
// and device, the session's graphics binding, and the spec's order of calls.
#include <gtest/gtest.h>

#include "vulkan_client.hpp"

namespace mesen::simxr::test {
namespace {

template <typename F>
F function(XrInstance instance, const char* name) {
  PFN_xrVoidFunction f = nullptr;
  EXPECT_EQ(xrGetInstanceProcAddr(instance, name, &f), XR_SUCCESS) << name;
  return reinterpret_cast<F>(f);
}

TEST(VulkanEnable2, MakesTheInstanceAndDeviceAndBindsASession) {
  Client client(vulkan2_extensions);
  ASSERT_EQ(client.create_result, XR_SUCCESS);
  VulkanApp app(client);
  ASSERT_EQ(app.error, "");
  VulkanSession session(client, app);
  EXPECT_EQ(session.create_result, XR_SUCCESS);
  EXPECT_EQ(poll_states(client.instance),
            (std::vector<XrSessionState>{XR_SESSION_STATE_IDLE, XR_SESSION_STATE_READY}));
  EXPECT_TRUE(app.validation_messages.empty()) << app.validation_messages.front();
}

TEST(VulkanEnable2, RequirementsSpanVulkan10To13) {
  Client client(vulkan2_extensions);
  XrGraphicsRequirementsVulkanKHR requirements{XR_TYPE_GRAPHICS_REQUIREMENTS_VULKAN_KHR};
  const auto get = function<PFN_xrGetVulkanGraphicsRequirements2KHR>(client.instance,
                                                                     "xrGetVulkanGraphicsRequirements2KHR");
  ASSERT_EQ(get(client.instance, client.system, &requirements), XR_SUCCESS);
  EXPECT_EQ(requirements.minApiVersionSupported, XR_MAKE_VERSION(1, 0, 0));
  EXPECT_EQ(requirements.maxApiVersionSupported, XR_MAKE_VERSION(1, 3, 0));
  EXPECT_EQ(get(client.instance, client.system + 7, &requirements), XR_ERROR_SYSTEM_INVALID);
  XrGraphicsRequirementsVulkanKHR wrong_type{XR_TYPE_SYSTEM_PROPERTIES};
  EXPECT_EQ(get(client.instance, client.system, &wrong_type), XR_ERROR_VALIDATION_FAILURE);
}

TEST(VulkanEnable2, FunctionsNeedTheExtension) {
  Client client({XR_MND_HEADLESS_EXTENSION_NAME});
  PFN_xrVoidFunction f = nullptr;
  EXPECT_EQ(xrGetInstanceProcAddr(client.instance, "xrCreateVulkanInstanceKHR", &f), XR_ERROR_FUNCTION_UNSUPPORTED);
  EXPECT_EQ(xrGetInstanceProcAddr(client.instance, "xrGetVulkanGraphicsDeviceKHR", &f), XR_ERROR_FUNCTION_UNSUPPORTED);
}

TEST(VulkanEnable2, SessionWithoutRequirementsIsRefused) {
  Client client(vulkan2_extensions);
  VulkanApp app(client, VulkanEnable::enable2, false);
  ASSERT_EQ(app.error, "");
  VulkanSession session(client, app);
  EXPECT_EQ(session.create_result, XR_ERROR_GRAPHICS_REQUIREMENTS_CALL_MISSING);
}

TEST(VulkanEnable2, SessionWithoutBindingNeedsHeadless) {
  Client client(vulkan2_extensions);
  Session session(client);
  EXPECT_EQ(session.create_result, XR_ERROR_GRAPHICS_DEVICE_INVALID);
}

TEST(VulkanEnable2, BindingMustNameTheRuntimesPhysicalDevice) {
  Client client(vulkan2_extensions);
  VulkanApp app(client);
  ASSERT_EQ(app.error, "");
  XrGraphicsBindingVulkanKHR binding = app.binding();
  binding.physicalDevice = reinterpret_cast<VkPhysicalDevice>(&binding);  // not the one handed out
  XrSessionCreateInfo info{XR_TYPE_SESSION_CREATE_INFO};
  info.next = &binding;
  info.systemId = client.system;
  XrSession session = XR_NULL_HANDLE;
  EXPECT_EQ(xrCreateSession(client.instance, &info, &session), XR_ERROR_GRAPHICS_DEVICE_INVALID);
  binding = app.binding();
  binding.queueFamilyIndex = 99;  // no such queue family
  EXPECT_EQ(xrCreateSession(client.instance, &info, &session), XR_ERROR_GRAPHICS_DEVICE_INVALID);
}

TEST(VulkanEnable2, DeviceBeforePhysicalDeviceIsOutOfOrder) {
  Client client(vulkan2_extensions);
  const auto create = function<PFN_xrCreateVulkanDeviceKHR>(client.instance, "xrCreateVulkanDeviceKHR");
  VkDeviceCreateInfo device_info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  XrVulkanDeviceCreateInfoKHR info{XR_TYPE_VULKAN_DEVICE_CREATE_INFO_KHR};
  info.systemId = client.system;
  info.pfnGetInstanceProcAddr = vkGetInstanceProcAddr;
  info.vulkanCreateInfo = &device_info;
  VkDevice device = VK_NULL_HANDLE;
  VkResult vk = VK_SUCCESS;
  EXPECT_EQ(create(client.instance, &info, &device, &vk), XR_ERROR_CALL_ORDER_INVALID);
  info.vulkanCreateInfo = nullptr;
  EXPECT_EQ(create(client.instance, &info, &device, &vk), XR_ERROR_VALIDATION_FAILURE);
}

TEST(VulkanEnable1, AppMadeInstanceAndDeviceBindASession) {
  Client client(vulkan1_extensions);
  ASSERT_EQ(client.create_result, XR_SUCCESS);
  char text[64] = "unchanged";
  uint32_t count = 0;
  const auto instance_extensions =
      function<PFN_xrGetVulkanInstanceExtensionsKHR>(client.instance, "xrGetVulkanInstanceExtensionsKHR");
  ASSERT_EQ(instance_extensions(client.instance, client.system, sizeof text, &count, text), XR_SUCCESS);
  EXPECT_EQ(count, 1u);  // just the terminating NUL: the runtime needs no Vulkan extensions
  EXPECT_STREQ(text, "");
  VulkanApp app(client, VulkanEnable::enable1);
  ASSERT_EQ(app.error, "");
  VulkanSession session(client, app);
  EXPECT_EQ(session.create_result, XR_SUCCESS);
  EXPECT_TRUE(app.validation_messages.empty()) << app.validation_messages.front();
}

}  // namespace
}  // namespace mesen::simxr::test

namespace mesen::simxr::test {
namespace {

// The empty message lists above mean something only if the layer is really listening.
TEST(VulkanValidation, LayerReportsAnInvalidCall) {
  Client client(vulkan2_extensions);
  VulkanApp app(client);
  ASSERT_EQ(app.error, "");
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = 0;  // VUID-VkBufferCreateInfo-size-00912
  info.usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  VkBuffer buffer = VK_NULL_HANDLE;
  if (vkCreateBuffer(app.device, &info, nullptr, &buffer) == VK_SUCCESS) vkDestroyBuffer(app.device, buffer, nullptr);
  ASSERT_FALSE(app.validation_messages.empty());
  EXPECT_NE(app.validation_messages.front().find("size"), std::string::npos) << app.validation_messages.front();
}

}  // namespace
}  // namespace mesen::simxr::test
