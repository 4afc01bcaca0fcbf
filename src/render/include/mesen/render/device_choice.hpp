// Which physical device the renderer uses: it needs Vulkan 1.3 with dynamic rendering and
// synchronization2 and a graphics queue; among those it prefers a discrete GPU, then an
// integrated one, then a software one (lavapipe on CI). Plain data in and out, so the choice is
// tested without the devices.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>
#include <vector>

namespace mesen::render {

enum class DevicePreference {
  discrete_gpu,   // the fastest there is: discrete, integrated, virtual, then software
  software_only,  // a CPU device only (lavapipe): golden images are made on it
};

struct DeviceCandidate {
  std::string name;
  VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
  uint32_t api_version = 0;
  bool dynamic_rendering = false;
  bool synchronization2 = false;
  bool graphics_queue = false;
};

struct DeviceChoice {
  int index = -1;      // into the candidates, -1 when none will do
  std::string reason;  // when none will do: each candidate and why it was passed over
};

DeviceChoice choose_device(const std::vector<DeviceCandidate>& candidates, DevicePreference preference);

}  // namespace mesen::render
