// Every VkResult is checked and reported by name with the call that returned it (DESIGN.md,
// Errors): `vkCreateImage: VK_ERROR_OUT_OF_DEVICE_MEMORY`.
#pragma once

#include <vulkan/vulkan.h>

#include <stdexcept>
#include <string>

namespace mesen::render {

// Thrown at setup and by the renderer's calls; the message names the call and the result.
class VulkanError : public std::runtime_error {
 public:
  VulkanError(const std::string& call, VkResult result);
  VkResult result;
};

// "VK_ERROR_DEVICE_LOST", …; "VkResult(-1000)" for a code this file does not know.
std::string result_name(VkResult result);

// Throws VulkanError unless result is VK_SUCCESS. `call` names the Vulkan function (and, where it
// helps, what it was for: "vkCreateImage (depth target)").
inline void vk_check(VkResult result, const char* call) {
  if (result != VK_SUCCESS) throw VulkanError(call, result);
}

}  // namespace mesen::render
