// Offscreen colour + depth (+ resolve) images, dynamic rendering into them with
// synchronization2 barriers, and readback (offscreen_target.hpp).
#include "mesen/render/offscreen_target.hpp"

#include "mesen/render/vk_check.hpp"

#include <cstring>
#include <stdexcept>
#include <string>

namespace mesen::render {
namespace {

std::string size_text(const TargetDesc& d) {
  return std::to_string(d.width_px) + "x" + std::to_string(d.height_px) + " x" + std::to_string(d.samples);
}

VkImageMemoryBarrier2 image_barrier(VkImage image, VkImageAspectFlags aspect, VkImageLayout from, VkImageLayout to) {
  VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
  b.oldLayout = from;
  b.newLayout = to;
  b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image;
  b.subresourceRange = {aspect, 0, 1, 0, 1};
  return b;
}

void record_barriers(VkCommandBuffer commands, const VkImageMemoryBarrier2* barriers, uint32_t count) {
  VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dependency.imageMemoryBarrierCount = count;
  dependency.pImageMemoryBarriers = barriers;
  vkCmdPipelineBarrier2(commands, &dependency);
}

}  // namespace

OffscreenTarget::OffscreenTarget(Device& device, const TargetDesc& desc) : desc_(desc) {
  const VkPhysicalDeviceLimits& limits = device.properties().limits;
  if (desc.width_px == 0 || desc.height_px == 0 || desc.width_px > limits.maxFramebufferWidth ||
      desc.height_px > limits.maxFramebufferHeight)
    throw std::runtime_error("offscreen target " + size_text(desc) + ": the size is outside 1.." +
                             std::to_string(limits.maxFramebufferWidth) + "x" +
                             std::to_string(limits.maxFramebufferHeight) + " of " + device.name());
  const VkSampleCountFlags counts = limits.framebufferColorSampleCounts & limits.framebufferDepthSampleCounts;
  if ((counts & desc.samples) == 0 || (desc.samples != VK_SAMPLE_COUNT_1_BIT && desc.samples != VK_SAMPLE_COUNT_4_BIT))
    throw std::runtime_error("offscreen target " + size_text(desc) + ": " + device.name() +
                             " cannot render with this sample count (1 or 4 it supports: mask 0x" +
                             std::to_string(counts) + ")");
  const bool msaa = desc.samples != VK_SAMPLE_COUNT_1_BIT;
  const VkImageUsageFlags output_usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                                         VK_IMAGE_USAGE_SAMPLED_BIT;
  color_ = make_image(device,
                      {desc.width_px, desc.height_px, color_format,
                       msaa ? VkImageUsageFlags(VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT) : output_usage, desc.samples,
                       VK_IMAGE_ASPECT_COLOR_BIT},
                      "colour target " + size_text(desc));
  if (msaa)
    resolve_ = make_image(device,
                          {desc.width_px, desc.height_px, color_format, output_usage, VK_SAMPLE_COUNT_1_BIT,
                           VK_IMAGE_ASPECT_COLOR_BIT},
                          "resolve target " + size_text(desc));
  depth_ = make_image(device,
                      {desc.width_px, desc.height_px, depth_format, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                       desc.samples, VK_IMAGE_ASPECT_DEPTH_BIT},
                      "depth target " + size_text(desc));
}

void OffscreenTarget::begin_rendering(VkCommandBuffer commands, const glm::vec4& clear_linear) const {
  // Contents from earlier frames are discarded (UNDEFINED) and cleared; wait for the transfers
  // that read the last frame's output (write after read) and the last depth writes.
  VkImageMemoryBarrier2 barriers[3];
  uint32_t count = 0;
  for (const Image* image : {&color_, resolve_ ? &*resolve_ : nullptr}) {
    if (image == nullptr) continue;
    VkImageMemoryBarrier2 b = image_barrier(image->get(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                                            VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    b.srcStageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
    b.dstStageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
    b.dstAccessMask = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT;
    barriers[count++] = b;
  }
  VkImageMemoryBarrier2 d = image_barrier(depth_.get(), VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                                          VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
  d.srcStageMask = VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
  d.srcAccessMask = VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  d.dstStageMask = d.srcStageMask;
  d.dstAccessMask = VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  barriers[count++] = d;
  record_barriers(commands, barriers, count);

  VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  color.imageView = color_.view.get();
  color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  // With MSAA only the resolved image is kept.
  color.storeOp = resolve_ ? VK_ATTACHMENT_STORE_OP_DONT_CARE : VK_ATTACHMENT_STORE_OP_STORE;
  color.clearValue.color = {{clear_linear.r, clear_linear.g, clear_linear.b, clear_linear.a}};
  if (resolve_) {
    color.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
    color.resolveImageView = resolve_->view.get();
    color.resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  }
  VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depth.imageView = depth_.view.get();
  depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  depth.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  depth.clearValue.depthStencil = {1.0f, 0};
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = {{0, 0}, {desc_.width_px, desc_.height_px}};
  rendering.layerCount = 1;
  rendering.colorAttachmentCount = 1;
  rendering.pColorAttachments = &color;
  rendering.pDepthAttachment = &depth;
  vkCmdBeginRendering(commands, &rendering);
}

void OffscreenTarget::end_rendering(VkCommandBuffer commands) const {
  vkCmdEndRendering(commands);
  // Resolves count as colour attachment writes in the colour output stage (spec 8.8).
  VkImageMemoryBarrier2 b = image_barrier(output().get(), VK_IMAGE_ASPECT_COLOR_BIT,
                                          VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  b.srcStageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
  b.srcAccessMask = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
  b.dstStageMask = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
  b.dstAccessMask = VK_ACCESS_2_TRANSFER_READ_BIT;
  record_barriers(commands, &b, 1);
}

RgbaImage read_rgba8(Device& device, const OffscreenTarget& target) {
  const TargetDesc& desc = target.desc();
  const VkDeviceSize bytes = VkDeviceSize(desc.width_px) * desc.height_px * 4;
  Buffer staging = make_buffer(device, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true, "readback buffer");
  device.submit_and_wait([&](VkCommandBuffer commands) {
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {desc.width_px, desc.height_px, 1};
    vkCmdCopyImageToBuffer(commands, target.output().get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, staging.get(), 1,
                           &region);
    VkMemoryBarrier2 to_host{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
    to_host.srcStageMask = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
    to_host.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
    to_host.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
    to_host.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
    VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dependency.memoryBarrierCount = 1;
    dependency.pMemoryBarriers = &to_host;
    vkCmdPipelineBarrier2(commands, &dependency);
  });
  invalidate_for_host_reads(device, staging);
  RgbaImage image;
  image.width_px = desc.width_px;
  image.height_px = desc.height_px;
  image.rgba.resize(bytes);
  std::memcpy(image.rgba.data(), staging.memory.mapped(), bytes);  // tightly packed: bufferRowLength 0
  return image;
}

}  // namespace mesen::render
