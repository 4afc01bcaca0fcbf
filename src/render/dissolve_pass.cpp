// The dissolve: barriers, one triangle, barriers back (dissolve_pass.hpp).
#include "dissolve_pass.hpp"

#include "barriers.hpp"
#include "descriptor_writes.hpp"
#include "graphics_pipeline.hpp"
#include "pipeline_layouts.hpp"
#include "mesen/render/offscreen_target.hpp"
#include "mesen/render/vk_check.hpp"
#include "shader_code.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace mesen::render {
namespace {

constexpr uint32_t kMostFromImages = 8;  // a program has one outgoing picture; tests a few

// Where a target's own picture waits between frames (OffscreenTarget::end_rendering).
constexpr VkImageLayout kRestLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;

}  // namespace

DissolvePass::DissolvePass(Device& device) : device_(device) {
  const VkDevice d = device.device();
  VkSamplerCreateInfo sampler_info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  sampler_info.magFilter = VK_FILTER_NEAREST;
  sampler_info.minFilter = VK_FILTER_NEAREST;
  sampler_info.addressModeU = sampler_info.addressModeV = sampler_info.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  VkSampler sampler = VK_NULL_HANDLE;
  vk_check(vkCreateSampler(d, &sampler_info, nullptr, &sampler), "vkCreateSampler (dissolve)");
  sampler_ = UniqueSampler(d, sampler);

  set_layout_ = make_set_layout(d, {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}},
                                "vkCreateDescriptorSetLayout (dissolve)");
  const VkDescriptorSetLayout set_layout = set_layout_.get();
  layout_ = make_pipeline_layout(d, {&set_layout, 1}, {}, "vkCreatePipelineLayout (dissolve)");

  const UniqueShaderModule vert = make_shader_module(d, dissolve_vert_spirv(), "vkCreateShaderModule (dissolve.vert)");
  const UniqueShaderModule frag = make_shader_module(d, dissolve_frag_spirv(), "vkCreateShaderModule (dissolve.frag)");
  VkPipelineShaderStageCreateInfo stages[2]{};
  stages[0] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_VERTEX_BIT, vert.get(), "main", nullptr};
  stages[1] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_FRAGMENT_BIT, frag.get(), "main", nullptr};
  GraphicsPipelineDesc desc;
  desc.stages = stages;
  desc.layout = layout_.get();
  desc.cull = VK_CULL_MODE_NONE;
  desc.blend_by_constant = true;
  pipeline_ = make_graphics_pipeline(d, desc, "dissolve");

  const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kMostFromImages};
  VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pool_info.maxSets = kMostFromImages;
  pool_info.poolSizeCount = 1;
  pool_info.pPoolSizes = &size;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  vk_check(vkCreateDescriptorPool(d, &pool_info, nullptr, &pool), "vkCreateDescriptorPool (dissolve)");
  pool_ = UniqueDescriptorPool(d, pool);
  sets_.reserve(kMostFromImages);
}

VkDescriptorSet DissolvePass::set_for(VkImageView view) {
  for (const Bound& b : sets_)
    if (b.view == view) return b.set;
  if (sets_.size() == kMostFromImages)
    throw std::invalid_argument("dissolve: more than " + std::to_string(kMostFromImages) + " pictures dissolved from");
  const VkDescriptorSetLayout layout = set_layout_.get();
  VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  alloc.descriptorPool = pool_.get();
  alloc.descriptorSetCount = 1;
  alloc.pSetLayouts = &layout;
  VkDescriptorSet set = VK_NULL_HANDLE;
  vk_check(vkAllocateDescriptorSets(device_.device(), &alloc, &set), "vkAllocateDescriptorSets (dissolve)");
  write_descriptors(device_.device(), set, {image_write(0, sampler_.get(), view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL)});
  sets_.push_back({view, set});
  return set;
}

void DissolvePass::check(std::span<const Dissolve> dissolves) {
  for (size_t i = 0; i < dissolves.size(); ++i) {
    const Dissolve& d = dissolves[i];
    const std::string which = "dissolve " + std::to_string(i);
    if (d.from == nullptr || d.onto == nullptr || d.from == d.onto)
      throw std::invalid_argument(which + ": needs two targets");
    const TargetDesc& a = d.from->desc();
    const TargetDesc& b = d.onto->desc();
    if (a.width_px != b.width_px || a.height_px != b.height_px)
      throw std::invalid_argument(which + ": " + std::to_string(a.width_px) + "x" + std::to_string(a.height_px) + " onto " +
                                  std::to_string(b.width_px) + "x" + std::to_string(b.height_px) + " (the sizes must match)");
    if (a.layers != 1 || b.layers != 1) throw std::invalid_argument(which + ": one-layer targets only");
    if (d.from->final_layout() != kRestLayout || d.onto->final_layout() != kRestLayout)
      throw std::invalid_argument(which + ": the renderer's own pictures only (not an external image)");
    set_for(d.from->output_view());  // made now, so that record() cannot fail halfway
  }
}

void DissolvePass::record(VkCommandBuffer commands, std::span<const Dissolve> dissolves) {
  for (const Dissolve& d : dissolves) {
    const VkImage from = d.from->output_image(), onto = d.onto->output_image();
    // Every earlier write to either (the views' passes, their resolves) before these reads and writes.
    const Access written{VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT};
    const VkImageMemoryBarrier2 before[2] = {
        image_barrier(from, VK_IMAGE_ASPECT_COLOR_BIT, kRestLayout, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, written,
                      {VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT}),
        image_barrier(onto, VK_IMAGE_ASPECT_COLOR_BIT, kRestLayout, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, written,
                      {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                       VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT})};
    record_barriers(commands, before, 2);

    VkRenderingAttachmentInfo colour{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    colour.imageView = d.onto->output_view();
    colour.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    colour.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    colour.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    const TargetDesc& size = d.onto->desc();
    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = {{0, 0}, {size.width_px, size.height_px}};
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachments = &colour;
    vkCmdBeginRendering(commands, &rendering);
    vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.get());
    const VkViewport viewport{0.0f, 0.0f, float(size.width_px), float(size.height_px), 0.0f, 1.0f};
    const VkRect2D scissor{{0, 0}, {size.width_px, size.height_px}};
    vkCmdSetViewport(commands, 0, 1, &viewport);
    vkCmdSetScissor(commands, 0, 1, &scissor);
    const float w = std::clamp(d.from_weight, 0.0f, 1.0f);
    const float constants[4] = {w, w, w, w};
    vkCmdSetBlendConstants(commands, constants);
    const VkDescriptorSet set = set_for(d.from->output_view());
    vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), 0, 1, &set, 0, nullptr);
    vkCmdDraw(commands, 3, 1, 0, 0);
    vkCmdEndRendering(commands);

    // Both back where a frame leaves its pictures, visible to the readbacks and blits after.
    const Access transfers{VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT | VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                           VK_ACCESS_2_TRANSFER_READ_BIT | VK_ACCESS_2_MEMORY_READ_BIT};
    const VkImageMemoryBarrier2 after[2] = {
        image_barrier(from, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, kRestLayout,
                      {VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_NONE}, transfers),
        image_barrier(onto, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, kRestLayout,
                      {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT}, transfers)};
    record_barriers(commands, after, 2);
  }
}

}  // namespace mesen::render
