// An image to render into and read back: colour R8G8B8A8_SRGB and depth D32_SFLOAT at any size,
// optionally multisampled and resolved into a single-sample colour image; with two layers, a
// stereo target drawn once with multiview (view i into layer i: left eye 0, right eye 1, as
// OpenXR's array swapchain images). Bookworm's lavapipe has no headless surface, so CI renders
// here. An HMD swapchain image is the same thing with its output image made elsewhere: the
// second constructor wraps it (ExternalImage), and the target then makes only what the runtime
// does not give (the multisampled colour image, depth) and leaves the image in the layout the
// runtime wants.
#pragma once

#include "mesen/render/device.hpp"
#include "mesen/render/resources.hpp"
#include "mesen/render/rgba_image.hpp"

#include <glm/vec4.hpp>

#include <memory>
#include <optional>

namespace mesen::render {

struct TargetDesc {
  uint32_t width_px = 0;
  uint32_t height_px = 0;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;  // 1 or 4 (MSAA, resolved per layer)
  uint32_t layers = 1;  // 1, or 2 for stereo with multiview (VK_KHR_multiview, core in 1.1)
};

// An output image the target does not own: an OpenXR swapchain image (xrEnumerateSwapchainImages
// with XrSwapchainImageVulkan2KHR), R8G8B8A8_SRGB, TargetDesc::layers array layers, made with
// COLOR_ATTACHMENT usage, and TRANSFER_SRC to read it back, TRANSFER_DST where stereo is drawn
// layer by layer (renderer.hpp, StereoMode). It must outlive the target.
struct ExternalImage {
  VkImage image = VK_NULL_HANDLE;
  // Where end_rendering leaves it: OpenXR wants Vulkan swapchain images released in
  // COLOR_ATTACHMENT_OPTIMAL (XR_KHR_vulkan_enable2, "Swapchain Image Layout").
  VkImageLayout final_layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
};

// A depth image the target's depth goes to as well (an OpenXR depth swapchain image for
// XR_KHR_composition_layer_depth): D32_SFLOAT, TargetDesc::layers layers, made for depth attachment
// and TRANSFER_DST. After each frame it holds the frame's depth (0 at near_m … 1 at far_m, single
// sample: with MSAA sample 0), in final_layout. It must outlive the target.
struct ExternalDepth {
  VkImage image = VK_NULL_HANDLE;
  // OpenXR wants Vulkan depth swapchain images released in DEPTH_STENCIL_ATTACHMENT_OPTIMAL.
  VkImageLayout final_layout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
};

class OffscreenTarget {
 public:
  static constexpr VkFormat color_format = VK_FORMAT_R8G8B8A8_SRGB;
  static constexpr VkFormat depth_format = VK_FORMAT_D32_SFLOAT;

  // Throws when the device cannot render at this size or sample count.
  OffscreenTarget(Device& device, const TargetDesc& desc);
  // Renders into `output` (and, with MSAA, resolves into it); the same checks, and a null image
  // is refused.
  OffscreenTarget(Device& device, const TargetDesc& desc, const ExternalImage& output);
  // And the depth copied to depth_output at the end of each frame (a null image is refused).
  OffscreenTarget(Device& device, const TargetDesc& desc, const ExternalImage& output, const ExternalDepth& depth_output);

  const TargetDesc& desc() const { return desc_; }
  // The views a pipeline drawing here must name (VkPipelineRenderingCreateInfo::viewMask): 0
  // for one layer, 0b11 for two.
  uint32_t view_mask() const { return desc_.layers > 1 ? (1u << desc_.layers) - 1u : 0u; }
  // The single-sample colour image that holds the finished picture (the resolve image with MSAA,
  // or the external image), whoever owns it, and the layout end_rendering leaves it in.
  VkImage output_image() const { return output_image_; }
  VkImageView output_view() const { return output_view_; }
  VkImageLayout final_layout() const { return final_layout_; }

  // Records the barriers into attachment layouts and vkCmdBeginRendering, clearing colour to
  // clear_linear (linear RGBA; the sRGB format encodes it) and depth to 1 (far).
  void begin_rendering(VkCommandBuffer commands, const glm::vec4& clear_linear) const;
  // Records vkCmdEndRendering and the barrier that leaves the output in final_layout():
  // TRANSFER_SRC_OPTIMAL for the target's own image, its colour writes visible to transfers
  // (readback, copies); an external image's layout, visible to whatever comes next.
  void end_rendering(VkCommandBuffer commands) const;
  // The same for one layer of a stereo target on its own (viewMask 0), for drivers whose
  // multiview is not to be trusted (renderer.hpp, StereoMode): drawn into a one-layer scratch
  // target (made with the stereo target) and copied into the layer, because lavapipe also
  // resolves MSAA into layer 0 whatever layer the resolve view names.
  void begin_rendering_layer(VkCommandBuffer commands, const glm::vec4& clear_linear, uint32_t layer) const;
  void end_rendering_layer(VkCommandBuffer commands, uint32_t layer) const;

 private:
  void make_images(Device& device, bool own_output);
  VkImage kept_depth() const { return depth_resolve_ ? depth_resolve_->get() : depth_.get(); }
  // Copies layers of the kept depth (after end_rendering) into depth_output_, left in its final layout.
  void copy_depth_out(VkCommandBuffer commands, VkImage from, uint32_t from_layer, uint32_t to_layer, uint32_t count) const;

  TargetDesc desc_;
  std::optional<Image> color_;    // rendered into: multisampled when desc_.samples > 1; none when
                                  // an external image is drawn into directly
  std::optional<Image> resolve_;  // the target's own output with MSAA
  Image depth_;
  UniqueImageView external_view_;  // of an external output image
  VkImage output_image_ = VK_NULL_HANDLE;
  VkImageView output_view_ = VK_NULL_HANDLE;
  VkImageLayout final_layout_ = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  std::unique_ptr<OffscreenTarget> layer_scratch_;  // one layer, for begin_rendering_layer (stereo only)
  // The depth is stored (and, with MSAA, resolved into depth_resolve_) for an external depth
  // output, or for the stereo target whose layer scratch this is.
  bool keep_depth_ = false;
  std::optional<Image> depth_resolve_;
  VkImage depth_output_ = VK_NULL_HANDLE;
  VkImageLayout depth_final_layout_ = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
};

// Copies the output to the host (after the frames that drew it have finished), from and back to
// its final layout. A stereo target
// comes back side by side, layer 0 (the left eye) on the left, as simxr's capture lays it out.
RgbaImage read_rgba8(Device& device, const OffscreenTarget& target);
// One layer of the output (throws std::out_of_range past the last).
RgbaImage read_rgba8_layer(Device& device, const OffscreenTarget& target, uint32_t layer);
// Records the copy of one layer of the output into `buffer` at `offset` (tightly packed RGBA8)
// and makes it visible to the host once the submission has finished; the output is left in its
// final layout. What read_rgba8_layer and FrameReadback record.
void record_output_copy(VkCommandBuffer commands, const OffscreenTarget& target, uint32_t layer, VkBuffer buffer,
                        VkDeviceSize offset);

}  // namespace mesen::render
