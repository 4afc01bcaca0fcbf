// Ranks the candidates that meet the renderer's needs (device_choice.hpp).
#include "mesen/render/device_choice.hpp"

namespace mesen::render {
namespace {

int rank(VkPhysicalDeviceType type, DevicePreference preference) {
  if (preference == DevicePreference::software_only) return type == VK_PHYSICAL_DEVICE_TYPE_CPU ? 1 : 0;
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
      return 5;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
      return 4;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
      return 3;
    case VK_PHYSICAL_DEVICE_TYPE_CPU:
      return 2;
    default:
      return 1;
  }
}

std::string version_text(uint32_t v) {
  return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v));
}

}  // namespace

DeviceChoice choose_device(const std::vector<DeviceCandidate>& candidates, DevicePreference preference) {
  DeviceChoice choice;
  int best_rank = 0;
  for (size_t i = 0; i < candidates.size(); ++i) {
    const DeviceCandidate& c = candidates[i];
    std::string problem;
    if (c.api_version < VK_API_VERSION_1_3)
      problem = "Vulkan " + version_text(c.api_version) + ", needs 1.3";
    else if (!c.dynamic_rendering)
      problem = "no dynamicRendering";
    else if (!c.synchronization2)
      problem = "no synchronization2";
    else if (!c.graphics_queue)
      problem = "no graphics queue";
    else if (rank(c.type, preference) == 0)
      problem = "not a software (CPU) device";
    if (!problem.empty()) {
      choice.reason += (choice.reason.empty() ? "" : "; ") + c.name + ": " + problem;
      continue;
    }
    if (const int r = rank(c.type, preference); r > best_rank) {
      best_rank = r;
      choice.index = static_cast<int>(i);
    }
  }
  if (candidates.empty()) choice.reason = "the Vulkan loader found no device (is mesa-vulkan-drivers installed?)";
  if (choice.index >= 0) choice.reason.clear();
  return choice;
}

}  // namespace mesen::render
