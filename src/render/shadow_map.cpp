// Shadow map image, comparison sampler and its rendering barriers (shadow_map.hpp).
#include "shadow_map.hpp"

#include "barriers.hpp"
#include "mesen/render/vk_check.hpp"

#include <string>

namespace mesen::render {

ShadowMap::ShadowMap(Device& device, uint32_t size_px) : size_px_(size_px) {
  image_ = make_image(device,
                      {size_px, size_px, format,
                       VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                           VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                       VK_SAMPLE_COUNT_1_BIT, VK_IMAGE_ASPECT_DEPTH_BIT},
                      "shadow map " + std::to_string(size_px) + "²");
  static_image_ = make_image(device,
                             {size_px, size_px, format,
                              VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                              VK_SAMPLE_COUNT_1_BIT, VK_IMAGE_ASPECT_DEPTH_BIT},
                             "static shadow map " + std::to_string(size_px) + "²");
  VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  // Linear filtering with a compare op: each lookup is the bilinear weight of four texel tests
  // (Vulkan spec, "Depth Compare Operation"). Outside the map: the border depth 1, lit.
  info.magFilter = VK_FILTER_LINEAR;
  info.minFilter = VK_FILTER_LINEAR;
  info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  info.addressModeU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
  info.addressModeV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
  info.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
  info.borderColor = VK_BORDER_COLOR_FLOAT_OPAQUE_WHITE;
  info.compareEnable = VK_TRUE;
  info.compareOp = VK_COMPARE_OP_LESS_OR_EQUAL;  // lit where the fragment is no farther than the nearest caster
  info.maxLod = 0.0f;
  VkSampler sampler = VK_NULL_HANDLE;
  vk_check(vkCreateSampler(device.device(), &info, nullptr, &sampler), "vkCreateSampler (shadow map)");
  sampler_ = UniqueSampler(device.device(), sampler);
}

namespace {

constexpr VkPipelineStageFlags2 depth_tests =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
constexpr Access depth_attachment{depth_tests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                                                   VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT};
constexpr Access depth_written{depth_tests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT};
constexpr Access copy_read{VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT};
constexpr Access copy_written{VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT};
constexpr Access sampled{VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};

void move(VkCommandBuffer commands, VkImage image, VkImageLayout from, VkImageLayout to, Access before, Access after) {
  record_barrier(commands, image_barrier(image, VK_IMAGE_ASPECT_DEPTH_BIT, from, to, before, after));
}

}  // namespace

void ShadowMap::begin(VkCommandBuffer commands, VkImageView view, VkAttachmentLoadOp load) const {
  VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depth.imageView = view;
  depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depth.loadOp = load;
  depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  depth.clearValue.depthStencil = {1.0f, 0};
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = {{0, 0}, {size_px_, size_px_}};
  rendering.layerCount = 1;
  rendering.pDepthAttachment = &depth;
  vkCmdBeginRendering(commands, &rendering);
  const VkViewport viewport{0.0f, 0.0f, float(size_px_), float(size_px_), 0.0f, 1.0f};
  const VkRect2D scissor{{0, 0}, {size_px_, size_px_}};
  vkCmdSetViewport(commands, 0, 1, &viewport);
  vkCmdSetScissor(commands, 0, 1, &scissor);
}

void ShadowMap::begin_rendering(VkCommandBuffer commands) const {
  // Last frame's contents are discarded; wait for the fragment shaders that read them.
  move(commands, image_.get(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
       {VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT}, depth_attachment);
  begin(commands, image_.view.get(), VK_ATTACHMENT_LOAD_OP_CLEAR);
}

void ShadowMap::begin_static_rendering(VkCommandBuffer commands) const {
  // After the copies that read the last static map.
  move(commands, static_image_.get(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
       {VK_PIPELINE_STAGE_2_COPY_BIT}, depth_attachment);
  begin(commands, static_image_.view.get(), VK_ATTACHMENT_LOAD_OP_CLEAR);
}

void ShadowMap::end_static_rendering(VkCommandBuffer commands) const {
  vkCmdEndRendering(commands);
  move(commands, static_image_.get(), VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
       depth_written, copy_read);
}

void ShadowMap::begin_rendering_over_static(VkCommandBuffer commands) const {
  // Last frame's contents are replaced by the copy; wait for the fragment shaders that read them.
  move(commands, image_.get(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
       {VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT}, copy_written);
  VkImageCopy2 region{VK_STRUCTURE_TYPE_IMAGE_COPY_2};
  region.srcSubresource = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 0, 1};
  region.dstSubresource = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 0, 1};
  region.extent = {size_px_, size_px_, 1};
  VkCopyImageInfo2 copy{VK_STRUCTURE_TYPE_COPY_IMAGE_INFO_2};
  copy.srcImage = static_image_.get();
  copy.srcImageLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  copy.dstImage = image_.get();
  copy.dstImageLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
  copy.regionCount = 1;
  copy.pRegions = &region;
  vkCmdCopyImage2(commands, &copy);
  move(commands, image_.get(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
       copy_written, depth_attachment);
  begin(commands, image_.view.get(), VK_ATTACHMENT_LOAD_OP_LOAD);
}

void ShadowMap::end_rendering(VkCommandBuffer commands) const {
  vkCmdEndRendering(commands);
  move(commands, image_.get(), VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, read_layout, depth_written, sampled);
}

}  // namespace mesen::render
