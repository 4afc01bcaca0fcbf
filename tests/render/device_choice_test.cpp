// Device choice from plain descriptions: needs first, then discrete before integrated before CPU.
#include "mesen/render/device_choice.hpp"

#include <gtest/gtest.h>

namespace mesen::render {
namespace {

DeviceCandidate good(const char* name, VkPhysicalDeviceType type) {
  return {name, type, VK_API_VERSION_1_3, true, true, true};
}

TEST(DeviceChoice, PrefersADiscreteGpuOverIntegratedAndLavapipe) {
  const std::vector<DeviceCandidate> c = {good("llvmpipe", VK_PHYSICAL_DEVICE_TYPE_CPU),
                                          good("igpu", VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU),
                                          good("dgpu", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU)};
  EXPECT_EQ(choose_device(c, DevicePreference::discrete_gpu).index, 2);
  EXPECT_EQ(choose_device({c[0], c[1]}, DevicePreference::discrete_gpu).index, 1);
}

TEST(DeviceChoice, FallsBackToLavapipe) {
  EXPECT_EQ(choose_device({good("llvmpipe", VK_PHYSICAL_DEVICE_TYPE_CPU)}, DevicePreference::discrete_gpu).index, 0);
}

TEST(DeviceChoice, SoftwareOnlyTakesTheCpuDeviceEvenBesideAGpu) {
  const std::vector<DeviceCandidate> c = {good("dgpu", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU),
                                          good("llvmpipe", VK_PHYSICAL_DEVICE_TYPE_CPU)};
  EXPECT_EQ(choose_device(c, DevicePreference::software_only).index, 1);
  const DeviceChoice none = choose_device({c[0]}, DevicePreference::software_only);
  EXPECT_EQ(none.index, -1);
  EXPECT_NE(none.reason.find("dgpu: not a software (CPU) device"), std::string::npos) << none.reason;
}

TEST(DeviceChoice, PassesOverDevicesWithoutVulkan13OrItsFeaturesAndSaysWhy) {
  DeviceCandidate old = good("old", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU);
  old.api_version = VK_API_VERSION_1_2;
  DeviceCandidate no_dr = good("no_dr", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU);
  no_dr.dynamic_rendering = false;
  DeviceCandidate no_sync2 = good("no_sync2", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU);
  no_sync2.synchronization2 = false;
  DeviceCandidate no_queue = good("no_queue", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU);
  no_queue.graphics_queue = false;
  const DeviceChoice none = choose_device({old, no_dr, no_sync2, no_queue}, DevicePreference::discrete_gpu);
  EXPECT_EQ(none.index, -1);
  EXPECT_EQ(none.reason,
            "old: Vulkan 1.2, needs 1.3; no_dr: no dynamicRendering; no_sync2: no synchronization2; "
            "no_queue: no graphics queue");
  EXPECT_EQ(choose_device({old, good("cpu", VK_PHYSICAL_DEVICE_TYPE_CPU)}, DevicePreference::discrete_gpu).index, 1);
}

TEST(DeviceChoice, NoDevicesSaysWhatToInstall) {
  const DeviceChoice none = choose_device({}, DevicePreference::discrete_gpu);
  EXPECT_EQ(none.index, -1);
  EXPECT_NE(none.reason.find("mesa-vulkan-drivers"), std::string::npos);
}

}  // namespace
}  // namespace mesen::render
