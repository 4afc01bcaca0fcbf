// Offscreen colour + depth (+ resolve) images, dynamic rendering into them with
// synchronization2 barriers, and readback (offscreen_target.hpp).
#include "mesen/render/offscreen_target.hpp"

#include "barriers.hpp"

#include "mesen/render/vk_check.hpp"

#include <cstring>
#include <stdexcept>
#include <string>

namespace mesen::render {
namespace {

std::string size_text(const TargetDesc& d) {
  return std::to_string(d.width_px) + "x" + std::to_string(d.height_px) + " x" + std::to_string(d.samples) +
         (d.layers > 1 ? " (" + std::to_string(d.layers) + " layers)" : "");
}

// The checks both constructors make.
void check_desc(Device& device, const TargetDesc& desc) {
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
  if (desc.layers != 1 && desc.layers != 2)
    throw std::runtime_error("offscreen target " + size_text(desc) + ": 1 layer, or 2 for stereo, not " +
                             std::to_string(desc.layers));
}

}  // namespace

OffscreenTarget::OffscreenTarget(Device& device, const TargetDesc& desc) : desc_(desc) {
  check_desc(device, desc);
  make_images(device, true);
}

OffscreenTarget::OffscreenTarget(Device& device, const TargetDesc& desc, const ExternalImage& output)
    : desc_(desc) {
  check_desc(device, desc);
  final_layout_ = output.final_layout;
  if (output.image == VK_NULL_HANDLE) throw std::runtime_error("offscreen target " + size_text(desc) + ": the external image is null");
  VkImageViewCreateInfo view_info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  view_info.image = output.image;
  view_info.viewType = desc.layers > 1 ? VK_IMAGE_VIEW_TYPE_2D_ARRAY : VK_IMAGE_VIEW_TYPE_2D;
  view_info.format = color_format;
  view_info.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, desc.layers};
  VkImageView view = VK_NULL_HANDLE;
  vk_check(vkCreateImageView(device.device(), &view_info, nullptr, &view), "vkCreateImageView (external target image)");
  external_view_ = UniqueImageView(device.device(), view);
  output_image_ = output.image;
  output_view_ = view;
  make_images(device, false);
}

OffscreenTarget::OffscreenTarget(Device& device, const TargetDesc& desc, const ExternalImage& output,
                                 const ExternalDepth& depth_output)
    : OffscreenTarget(device, desc, output) {
  if (depth_output.image == VK_NULL_HANDLE)
    throw std::runtime_error("offscreen target " + size_text(desc) + ": the external depth image is null");
  depth_output_ = depth_output.image;
  depth_final_layout_ = depth_output.final_layout;
  keep_depth_ = true;
  make_images(device, false);  // again, now keeping the depth (the colour view made above stays)
}

void OffscreenTarget::make_images(Device& device, bool own_output) {
  const TargetDesc& desc = desc_;
  const bool msaa = desc.samples != VK_SAMPLE_COUNT_1_BIT;
  // TRANSFER_DST: a stereo target's layers drawn one by one are copied in (begin_rendering_layer).
  const VkImageUsageFlags output_usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                                         VK_IMAGE_USAGE_SAMPLED_BIT |
                                         (desc.layers > 1 ? VkImageUsageFlags(VK_IMAGE_USAGE_TRANSFER_DST_BIT) : 0u);
  if (msaa || own_output)
    color_ = make_image(device,
                        {desc.width_px, desc.height_px, color_format,
                         msaa ? VkImageUsageFlags(VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT) : output_usage, desc.samples,
                         VK_IMAGE_ASPECT_COLOR_BIT, desc.layers},
                        "colour target " + size_text(desc));
  if (msaa && own_output)
    resolve_ = make_image(device,
                          {desc.width_px, desc.height_px, color_format, output_usage, VK_SAMPLE_COUNT_1_BIT,
                           VK_IMAGE_ASPECT_COLOR_BIT, desc.layers},
                          "resolve target " + size_text(desc));
  // A kept depth is copied out: from the depth itself, or from its single-sample resolve.
  const VkImageUsageFlags depth_usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT |
                                        (keep_depth_ && !msaa ? VkImageUsageFlags(VK_IMAGE_USAGE_TRANSFER_SRC_BIT) : 0u);
  depth_ = make_image(device,
                      {desc.width_px, desc.height_px, depth_format, depth_usage, desc.samples, VK_IMAGE_ASPECT_DEPTH_BIT,
                       desc.layers},
                      "depth target " + size_text(desc));
  if (keep_depth_ && msaa)
    depth_resolve_ = make_image(device,
                                {desc.width_px, desc.height_px, depth_format,
                                 VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                 VK_SAMPLE_COUNT_1_BIT, VK_IMAGE_ASPECT_DEPTH_BIT, desc.layers},
                                "depth resolve target " + size_text(desc));
  if (own_output) {
    const Image& out = resolve_ ? *resolve_ : *color_;
    output_image_ = out.get();
    output_view_ = out.view.get();
  }
  // Made up front, not on first use while a frame is recorded: a stereo target drawn layer by
  // layer (renderer.hpp, StereoMode) draws each layer here first.
  if (desc.layers > 1) {
    layer_scratch_ = std::make_unique<OffscreenTarget>(device, TargetDesc{desc.width_px, desc.height_px, desc.samples, 1});
    if (keep_depth_) {
      layer_scratch_->keep_depth_ = true;
      layer_scratch_->make_images(device, true);
    }
  }
}

void OffscreenTarget::copy_depth_out(VkCommandBuffer commands, VkImage from, uint32_t from_layer, uint32_t to_layer,
                                     uint32_t count) const {
  // The depth writes (and a depth resolve's, which run as the colour output's) before the copy.
  record_barrier(commands, image_barrier(from, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                                         VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                         {VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                                          VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT},
                                         {VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT}, from_layer, count));
  record_barrier(commands, image_barrier(depth_output_, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                                         VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, {VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT},
                                         {VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT}, to_layer, count));
  VkImageCopy region{};
  region.srcSubresource = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, from_layer, count};
  region.dstSubresource = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, to_layer, count};
  region.extent = {desc_.width_px, desc_.height_px, 1};
  vkCmdCopyImage(commands, from, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, depth_output_, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                 &region);
  record_barrier(commands, image_barrier(depth_output_, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                         depth_final_layout_, {VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT},
                                         {VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT}, to_layer, count));
}

void OffscreenTarget::begin_rendering_layer(VkCommandBuffer commands, const glm::vec4& clear_linear,
                                            uint32_t layer) const {
  (void)layer;
  layer_scratch_->begin_rendering(commands, clear_linear);
}

void OffscreenTarget::end_rendering_layer(VkCommandBuffer commands, uint32_t layer) const {
  layer_scratch_->end_rendering(commands);  // its output now TRANSFER_SRC, writes visible to transfers
  if (depth_output_ != VK_NULL_HANDLE) copy_depth_out(commands, layer_scratch_->kept_depth(), 0, layer, 1);
  // The layer's earlier contents are replaced whole: wait for transfers that read it (readback).
  record_barrier(commands, image_barrier(output_image(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                                         VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, {VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT},
                                         {VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT}, layer, 1));
  VkImageCopy region{};
  region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, layer, 1};
  region.extent = {desc_.width_px, desc_.height_px, 1};
  vkCmdCopyImage(commands, layer_scratch_->output_image(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, output_image(),
                 VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
  // As end_rendering leaves a target: in its final layout, the copy visible to what reads it.
  record_barrier(commands, image_barrier(output_image(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                         final_layout_, {VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT},
                                         {VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                                          VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT},
                                         layer, 1));
}

void OffscreenTarget::begin_rendering(VkCommandBuffer commands, const glm::vec4& clear_linear) const {
  const uint32_t first_layer = 0;
  const uint32_t layer_count = desc_.layers;
  // Contents from earlier frames are discarded (UNDEFINED) and cleared; wait for the transfers
  // that read the last frame's output (write after read) and the last depth writes.
  VkImageMemoryBarrier2 barriers[4];
  uint32_t count = 0;
  // The image drawn into (multisampled, or the output itself) and, with MSAA, the output resolved into.
  const VkImage drawn = color_ ? color_->get() : output_image_;
  for (const VkImage image : {drawn, drawn != output_image_ ? output_image_ : VK_NULL_HANDLE}) {
    if (image == VK_NULL_HANDLE) continue;
    barriers[count++] = image_barrier(
        image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
        {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT},
        {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
         VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT},
        first_layer, layer_count);
  }
  const VkPipelineStageFlags2 depth_tests =
      VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
  // (A kept depth was read by the last frame's copy out: transfers too.)
  for (const VkImage image : {depth_.get(), depth_resolve_ ? depth_resolve_->get() : VK_NULL_HANDLE}) {
    if (image == VK_NULL_HANDLE) continue;
    barriers[count++] = image_barrier(
        image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
        {depth_tests | VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
         VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT},
        {depth_tests | VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
         VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT},
        first_layer, layer_count);
  }
  record_barriers(commands, barriers, count);

  VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  const bool msaa = desc_.samples != VK_SAMPLE_COUNT_1_BIT;
  color.imageView = color_ ? color_->view.get() : output_view_;
  color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  // With MSAA only the resolved image is kept.
  color.storeOp = msaa ? VK_ATTACHMENT_STORE_OP_DONT_CARE : VK_ATTACHMENT_STORE_OP_STORE;
  color.clearValue.color = {{clear_linear.r, clear_linear.g, clear_linear.b, clear_linear.a}};
  if (msaa) {
    color.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
    color.resolveImageView = output_view_;
    color.resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  }
  VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depth.imageView = depth_.view.get();
  depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  // Kept: stored single-sample, or resolved (sample 0, which every device supports) with MSAA.
  depth.storeOp = keep_depth_ && !msaa ? VK_ATTACHMENT_STORE_OP_STORE : VK_ATTACHMENT_STORE_OP_DONT_CARE;
  depth.clearValue.depthStencil = {1.0f, 0};
  if (depth_resolve_) {
    depth.resolveMode = VK_RESOLVE_MODE_SAMPLE_ZERO_BIT;
    depth.resolveImageView = depth_resolve_->view.get();
    depth.resolveImageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  }
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = {{0, 0}, {desc_.width_px, desc_.height_px}};
  rendering.layerCount = 1;          // used only without multiview
  rendering.viewMask = view_mask();  // multiview: view i into layer i of every attachment
  rendering.colorAttachmentCount = 1;
  rendering.pColorAttachments = &color;
  rendering.pDepthAttachment = &depth;
  vkCmdBeginRendering(commands, &rendering);
}

void OffscreenTarget::end_rendering(VkCommandBuffer commands) const {
  const uint32_t first_layer = 0;
  const uint32_t layer_count = desc_.layers;
  vkCmdEndRendering(commands);
  // Resolves count as colour attachment writes in the colour output stage (spec 8.8).
  // Handed on (an XR compositor): visible to anything after this submission.
  const Access after = final_layout_ == VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL
                           ? Access{VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT}
                           : Access{VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                                    VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT};
  record_barrier(commands, image_barrier(output_image(), VK_IMAGE_ASPECT_COLOR_BIT,
                                         VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, final_layout_,
                                         {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                                          VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT},
                                         after, first_layer, layer_count));
  if (depth_output_ != VK_NULL_HANDLE) copy_depth_out(commands, kept_depth(), first_layer, first_layer, layer_count);
}

void record_output_copy(VkCommandBuffer commands, const OffscreenTarget& target, uint32_t layer, VkBuffer buffer,
                        VkDeviceSize offset) {
  const TargetDesc& desc = target.desc();
  const VkImageLayout final_layout = target.final_layout();
  // An external image rests in its own layout: into TRANSFER_SRC for the copy and back.
  const bool moves = final_layout != VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  if (moves)
    record_barrier(commands, image_barrier(target.output_image(), VK_IMAGE_ASPECT_COLOR_BIT, final_layout,
                                           VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                           {VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT},
                                           {VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT}, layer, 1));
  VkBufferImageCopy region{};
  region.bufferOffset = offset;
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, layer, 1};
  region.imageExtent = {desc.width_px, desc.height_px, 1};
  vkCmdCopyImageToBuffer(commands, target.output_image(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer, 1, &region);
  if (moves)
    record_barrier(commands, image_barrier(target.output_image(), VK_IMAGE_ASPECT_COLOR_BIT,
                                           VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, final_layout,
                                           {VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_NONE},
                                           {VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT}, layer, 1));
  record_memory_barrier(commands, {VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT},
                        {VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT});
}

RgbaImage read_rgba8_layer(Device& device, const OffscreenTarget& target, uint32_t layer) {
  const TargetDesc& desc = target.desc();
  if (layer >= desc.layers)
    throw std::out_of_range("read_rgba8_layer: layer " + std::to_string(layer) + " of a target with " +
                            std::to_string(desc.layers));
  const VkDeviceSize bytes = VkDeviceSize(desc.width_px) * desc.height_px * 4;
  Buffer staging = make_buffer(device, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true, "readback buffer");
  device.submit_and_wait([&](VkCommandBuffer commands) { record_output_copy(commands, target, layer, staging.get(), 0); });
  invalidate_for_host_reads(device, staging);
  RgbaImage image;
  image.width_px = desc.width_px;
  image.height_px = desc.height_px;
  image.rgba.resize(bytes);
  std::memcpy(image.rgba.data(), staging.memory.mapped(), bytes);  // tightly packed: bufferRowLength 0
  return image;
}

RgbaImage read_rgba8(Device& device, const OffscreenTarget& target) {
  const TargetDesc& desc = target.desc();
  if (desc.layers == 1) return read_rgba8_layer(device, target, 0);
  RgbaImage side_by_side;
  side_by_side.width_px = desc.width_px * desc.layers;
  side_by_side.height_px = desc.height_px;
  side_by_side.rgba.resize(std::size_t(side_by_side.width_px) * desc.height_px * 4);
  const std::size_t row_bytes = std::size_t(desc.width_px) * 4;
  for (uint32_t layer = 0; layer < desc.layers; ++layer) {
    const RgbaImage one = read_rgba8_layer(device, target, layer);
    for (uint32_t y = 0; y < desc.height_px; ++y)
      std::memcpy(&side_by_side.rgba[(std::size_t(y) * side_by_side.width_px + std::size_t(layer) * desc.width_px) * 4],
                  &one.rgba[y * row_bytes], row_bytes);
  }
  return side_by_side;
}

}  // namespace mesen::render
