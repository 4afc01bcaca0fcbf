// Swapchains on the app's Vulkan device (spec §10.1, XR_KHR_vulkan_enable "Swapchain images"):
// three images each (one for STATIC_IMAGE), already in the attachment layout when first acquired,
// and the strict acquire → wait → release order.
#include "swapchain.hpp"

#include <algorithm>
#include <cstdio>
#include <memory>

#include "api.hpp"
#include "swapchain_formats.hpp"

namespace mesen::simxr {
namespace {

constexpr uint32_t images_per_swapchain = 3;

constexpr XrSwapchainUsageFlags known_usage_bits =
    XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT | XR_SWAPCHAIN_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT |
    XR_SWAPCHAIN_USAGE_UNORDERED_ACCESS_BIT | XR_SWAPCHAIN_USAGE_TRANSFER_SRC_BIT |
    XR_SWAPCHAIN_USAGE_TRANSFER_DST_BIT | XR_SWAPCHAIN_USAGE_SAMPLED_BIT | XR_SWAPCHAIN_USAGE_MUTABLE_FORMAT_BIT |
    XR_SWAPCHAIN_USAGE_INPUT_ATTACHMENT_BIT_MND;

VkImageUsageFlags vulkan_usage(XrSwapchainUsageFlags usage) {
  VkImageUsageFlags flags = 0;
  if (usage & XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT) flags |= VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
  if (usage & XR_SWAPCHAIN_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT) flags |= VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
  if (usage & XR_SWAPCHAIN_USAGE_UNORDERED_ACCESS_BIT) flags |= VK_IMAGE_USAGE_STORAGE_BIT;
  if (usage & XR_SWAPCHAIN_USAGE_TRANSFER_SRC_BIT) flags |= VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  if (usage & XR_SWAPCHAIN_USAGE_TRANSFER_DST_BIT) flags |= VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  if (usage & XR_SWAPCHAIN_USAGE_SAMPLED_BIT) flags |= VK_IMAGE_USAGE_SAMPLED_BIT;
  if (usage & XR_SWAPCHAIN_USAGE_INPUT_ATTACHMENT_BIT_MND) flags |= VK_IMAGE_USAGE_INPUT_ATTACHMENT_BIT;
  // The runtime reads images back for frame capture (depth too: MESEN_SIMXR_CAPTURE_DEPTH).
  flags |= VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  return flags;
}

XrResult check_create_info(const XrSwapchainCreateInfo& info, const VulkanDevice& device) {
  if ((info.createFlags & ~(XR_SWAPCHAIN_CREATE_PROTECTED_CONTENT_BIT | XR_SWAPCHAIN_CREATE_STATIC_IMAGE_BIT)) != 0 ||
      (info.usageFlags & ~known_usage_bits) != 0)
    return XR_ERROR_VALIDATION_FAILURE;
  if (info.createFlags & XR_SWAPCHAIN_CREATE_PROTECTED_CONTENT_BIT) return XR_ERROR_FEATURE_UNSUPPORTED;
  const auto formats = supported_swapchain_formats(device);
  if (std::find(formats.begin(), formats.end(), info.format) == formats.end())
    return XR_ERROR_SWAPCHAIN_FORMAT_UNSUPPORTED;
  const bool depth = is_depth_format(static_cast<VkFormat>(info.format));
  if ((depth && (info.usageFlags & XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT)) ||
      (!depth && (info.usageFlags & XR_SWAPCHAIN_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT)))
    return XR_ERROR_FEATURE_UNSUPPORTED;
  if (info.width == 0 || info.height == 0 || info.arraySize == 0 || info.mipCount == 0 || info.sampleCount == 0)
    return XR_ERROR_VALIDATION_FAILURE;
  if (info.faceCount != 1 && info.faceCount != 6) return XR_ERROR_VALIDATION_FAILURE;
  if (info.width > max_image_side_px || info.height > max_image_side_px || info.sampleCount > 1)
    return XR_ERROR_FEATURE_UNSUPPORTED;
  if (info.faceCount == 6 && info.width != info.height) return XR_ERROR_VALIDATION_FAILURE;
  return XR_SUCCESS;
}

// Every image to the layout an acquired image must have (XR_KHR_vulkan_enable: compatible with
// COLOR_ATTACHMENT_OPTIMAL or DEPTH_STENCIL_ATTACHMENT_OPTIMAL).
VkResult transition_to_attachment(VulkanDevice& device, const XrSwapchain_T& swapchain) {
  const VkImageLayout layout =
      swapchain.depth ? VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL : VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  return device.run_commands([&](VkCommandBuffer commands) {
    std::vector<VkImageMemoryBarrier> barriers;
    for (const auto& image : swapchain.images) {
      VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
      b.srcAccessMask = 0;
      b.dstAccessMask = swapchain.depth ? VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT : VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
      b.oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
      b.newLayout = layout;
      b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
      b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
      b.image = image.image;
      b.subresourceRange = {image_aspects(swapchain.format), 0, VK_REMAINING_MIP_LEVELS, 0, VK_REMAINING_ARRAY_LAYERS};
      barriers.push_back(b);
    }
    const VkPipelineStageFlags dst_stage = swapchain.depth ? VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT |
                                                                 VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT
                                                           : VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    device.cmd_pipeline_barrier(commands, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, dst_stage, 0, 0, nullptr, 0, nullptr,
                                static_cast<uint32_t>(barriers.size()), barriers.data());
  });
}

XrResult make_images(VulkanDevice& device, XrSwapchain_T& swapchain) {
  const XrSwapchainCreateInfo& info = swapchain.info;
  const uint32_t count = (info.createFlags & XR_SWAPCHAIN_CREATE_STATIC_IMAGE_BIT) ? 1 : images_per_swapchain;
  for (uint32_t i = 0; i < count; ++i) {
    VkImageCreateInfo image_info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    if (info.faceCount == 6) image_info.flags |= VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT;
    if (info.usageFlags & XR_SWAPCHAIN_USAGE_MUTABLE_FORMAT_BIT) image_info.flags |= VK_IMAGE_CREATE_MUTABLE_FORMAT_BIT;
    image_info.imageType = VK_IMAGE_TYPE_2D;
    image_info.format = swapchain.format;
    image_info.extent = {info.width, info.height, 1};
    image_info.mipLevels = info.mipCount;
    image_info.arrayLayers = info.arraySize * info.faceCount;
    image_info.samples = VK_SAMPLE_COUNT_1_BIT;
    image_info.tiling = VK_IMAGE_TILING_OPTIMAL;
    image_info.usage = vulkan_usage(info.usageFlags);
    image_info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    image_info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    XrSwapchain_T::Image image;
    if (device.create_image(device.device, &image_info, nullptr, &image.image) != VK_SUCCESS)
      return XR_ERROR_OUT_OF_MEMORY;
    swapchain.images.push_back(image);  // owned from here, freed with the swapchain
    VkMemoryRequirements needs{};
    device.get_image_memory_requirements(device.device, image.image, &needs);
    const int type = device.memory_type(needs.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    if (type < 0) return XR_ERROR_RUNTIME_FAILURE;
    const VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO, nullptr, needs.size,
                                     static_cast<uint32_t>(type)};
    if (device.allocate_memory(device.device, &alloc, nullptr, &swapchain.images.back().memory) != VK_SUCCESS)
      return XR_ERROR_OUT_OF_MEMORY;
    if (device.bind_image_memory(device.device, image.image, swapchain.images.back().memory, 0) != VK_SUCCESS)
      return XR_ERROR_RUNTIME_FAILURE;
  }
  return transition_to_attachment(device, swapchain) == VK_SUCCESS ? XR_SUCCESS : XR_ERROR_RUNTIME_FAILURE;
}

void free_images(XrSwapchain_T& swapchain) {
  VulkanDevice& device = *swapchain.session->vulkan;
  for (const auto& image : swapchain.images) {
    if (image.image != VK_NULL_HANDLE) device.destroy_image(device.device, image.image, nullptr);
    if (image.memory != VK_NULL_HANDLE) device.free_memory(device.device, image.memory, nullptr);
  }
  swapchain.images.clear();
}

}  // namespace

void destroy_swapchain_locked(XrSwapchain_T* swapchain) {
  // The app may have just submitted work on these images; the runtime's copies are synchronous.
  swapchain->session->vulkan->queue_wait_idle(swapchain->session->vulkan->queue);
  free_images(*swapchain);
  auto& owned = swapchain->session->swapchains;
  owned.erase(std::find(owned.begin(), owned.end(), swapchain));
  registry().swapchains.erase(swapchain);
  delete swapchain;  // owned by the session since xrCreateSwapchain
}

XrResult enumerate_swapchain_formats(XrSession session, uint32_t capacity, uint32_t* count, int64_t* formats) {
  std::lock_guard lock(registry().mutex);
  if (!valid(session)) return XR_ERROR_HANDLE_INVALID;
  // A headless session has no graphics device and so no formats.
  const std::vector<int64_t> offered =
      session->vulkan ? supported_swapchain_formats(*session->vulkan) : std::vector<int64_t>{};
  return fill_array(capacity, count, formats, offered);
}

XrResult create_swapchain(XrSession session, const XrSwapchainCreateInfo* info, XrSwapchain* swapchain) {
  std::lock_guard lock(registry().mutex);
  if (!valid(session)) return XR_ERROR_HANDLE_INVALID;
  if (info == nullptr || swapchain == nullptr || info->type != XR_TYPE_SWAPCHAIN_CREATE_INFO)
    return XR_ERROR_VALIDATION_FAILURE;
  if (!session->vulkan) return XR_ERROR_SWAPCHAIN_FORMAT_UNSUPPORTED;
  if (const XrResult r = check_create_info(*info, *session->vulkan); r != XR_SUCCESS) return r;
  auto created = std::make_unique<XrSwapchain_T>();
  created->session = session;
  created->info = *info;
  created->info.next = nullptr;
  created->format = static_cast<VkFormat>(info->format);
  created->depth = is_depth_format(created->format);
  if (const XrResult r = make_images(*session->vulkan, *created); r != XR_SUCCESS) {
    free_images(*created);
    return r;
  }
  XrSwapchain_T* s = created.release();
  registry().swapchains.insert(s);
  session->swapchains.push_back(s);
  *swapchain = s;
  return XR_SUCCESS;
}

XrResult destroy_swapchain(XrSwapchain swapchain) {
  std::lock_guard lock(registry().mutex);
  if (!valid(swapchain)) return XR_ERROR_HANDLE_INVALID;
  destroy_swapchain_locked(swapchain);
  return XR_SUCCESS;
}

XrResult enumerate_swapchain_images(XrSwapchain swapchain, uint32_t capacity, uint32_t* count,
                                    XrSwapchainImageBaseHeader* images) {
  std::lock_guard lock(registry().mutex);
  if (!valid(swapchain)) return XR_ERROR_HANDLE_INVALID;
  if (count == nullptr) return XR_ERROR_VALIDATION_FAILURE;
  const auto n = static_cast<uint32_t>(swapchain->images.size());
  *count = n;
  if (capacity == 0) return XR_SUCCESS;
  if (images == nullptr) return XR_ERROR_VALIDATION_FAILURE;
  if (capacity < n) return XR_ERROR_SIZE_INSUFFICIENT;
  // XR_TYPE_SWAPCHAIN_IMAGE_VULKAN2_KHR is the same value (enable2 aliases the struct).
  auto* vulkan_images = reinterpret_cast<XrSwapchainImageVulkanKHR*>(images);
  for (uint32_t i = 0; i < n; ++i)
    if (vulkan_images[i].type != XR_TYPE_SWAPCHAIN_IMAGE_VULKAN_KHR) return XR_ERROR_VALIDATION_FAILURE;
  for (uint32_t i = 0; i < n; ++i) vulkan_images[i].image = swapchain->images[i].image;
  return XR_SUCCESS;
}

XrResult acquire_swapchain_image(XrSwapchain swapchain, const XrSwapchainImageAcquireInfo* info, uint32_t* index) {
  std::lock_guard lock(registry().mutex);
  if (!valid(swapchain)) return XR_ERROR_HANDLE_INVALID;
  if ((info != nullptr && info->type != XR_TYPE_SWAPCHAIN_IMAGE_ACQUIRE_INFO) || index == nullptr)
    return XR_ERROR_VALIDATION_FAILURE;
  const bool is_static = (swapchain->info.createFlags & XR_SWAPCHAIN_CREATE_STATIC_IMAGE_BIT) != 0;
  if (is_static && swapchain->static_acquired) return XR_ERROR_CALL_ORDER_INVALID;
  if (swapchain->acquired.size() == swapchain->images.size()) return XR_ERROR_CALL_ORDER_INVALID;
  *index = swapchain->next_image;
  swapchain->acquired.push_back(swapchain->next_image);
  swapchain->next_image = (swapchain->next_image + 1) % static_cast<uint32_t>(swapchain->images.size());
  swapchain->static_acquired = is_static;
  return XR_SUCCESS;
}

XrResult wait_swapchain_image(XrSwapchain swapchain, const XrSwapchainImageWaitInfo* info) {
  std::lock_guard lock(registry().mutex);
  if (!valid(swapchain)) return XR_ERROR_HANDLE_INVALID;
  if (info == nullptr || info->type != XR_TYPE_SWAPCHAIN_IMAGE_WAIT_INFO) return XR_ERROR_VALIDATION_FAILURE;
  // Only the oldest acquired image, and only once before its release (spec §10.1: "the
  // runtime must return XR_ERROR_CALL_ORDER_INVALID" when no image is acquired-and-unwaited in
  // order). The compositor never holds an image (copies are synchronous), so it is ready at once.
  if (swapchain->acquired.empty() || swapchain->oldest_waited) return XR_ERROR_CALL_ORDER_INVALID;
  swapchain->oldest_waited = true;
  return XR_SUCCESS;
}

XrResult release_swapchain_image(XrSwapchain swapchain, const XrSwapchainImageReleaseInfo* info) {
  std::lock_guard lock(registry().mutex);
  if (!valid(swapchain)) return XR_ERROR_HANDLE_INVALID;
  if (info != nullptr && info->type != XR_TYPE_SWAPCHAIN_IMAGE_RELEASE_INFO) return XR_ERROR_VALIDATION_FAILURE;
  // Releases the oldest acquired image, which must have been waited on.
  if (swapchain->acquired.empty() || !swapchain->oldest_waited) return XR_ERROR_CALL_ORDER_INVALID;
  swapchain->last_released = swapchain->acquired.front();
  swapchain->acquired.pop_front();
  swapchain->oldest_waited = false;
  return XR_SUCCESS;
}

}  // namespace mesen::simxr
