// An image to render into and read back: colour R8G8B8A8_SRGB and depth D32_SFLOAT at any size,
// optionally multisampled and resolved into a single-sample colour image; with two layers, a
// stereo target drawn once with multiview (view i into layer i: left eye 0, right eye 1, as
// OpenXR's array swapchain images). Bookworm's lavapipe has no headless surface, so CI renders
// here. An HMD swapchain image is the same thing with its output image made elsewhere: the
// images' users go through handles (output_image(), output_view()), so wrapping one is a
// constructor that takes a VkImage instead of making it (and leaves it in the layout the
// runtime wants rather than TRANSFER_SRC_OPTIMAL).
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

class OffscreenTarget {
 public:
  static constexpr VkFormat color_format = VK_FORMAT_R8G8B8A8_SRGB;
  static constexpr VkFormat depth_format = VK_FORMAT_D32_SFLOAT;

  // Throws when the device cannot render at this size or sample count.
  OffscreenTarget(Device& device, const TargetDesc& desc);

  const TargetDesc& desc() const { return desc_; }
  // The views a pipeline drawing here must name (VkPipelineRenderingCreateInfo::viewMask): 0
  // for one layer, 0b11 for two.
  uint32_t view_mask() const { return desc_.layers > 1 ? (1u << desc_.layers) - 1u : 0u; }
  // The single-sample colour image that holds the finished picture (the resolve image with MSAA).
  const Image& output() const { return resolve_ ? *resolve_ : color_; }
  // The output's handles, whoever owns the image: this target today; an OpenXR swapchain image
  // (desc.layers layers) wrapped by a constructor taking its VkImage is the next step, and the
  // renderer and readback use only these.
  VkImage output_image() const { return output().get(); }
  VkImageView output_view() const { return output().view.get(); }

  // Records the barriers into attachment layouts and vkCmdBeginRendering, clearing colour to
  // clear_linear (linear RGBA; the sRGB format encodes it) and depth to 1 (far).
  void begin_rendering(VkCommandBuffer commands, const glm::vec4& clear_linear) const;
  // Records vkCmdEndRendering and the barrier that leaves output() in TRANSFER_SRC_OPTIMAL, its
  // colour writes visible to transfers (readback, copies to swapchain images).
  void end_rendering(VkCommandBuffer commands) const;
  // The same for one layer of a stereo target on its own (viewMask 0), for drivers whose
  // multiview is not to be trusted (renderer.hpp, StereoMode): drawn into a one-layer scratch
  // target (made on first use) and copied into the layer, because lavapipe also resolves MSAA
  // into layer 0 whatever layer the resolve view names.
  void begin_rendering_layer(VkCommandBuffer commands, const glm::vec4& clear_linear, uint32_t layer) const;
  void end_rendering_layer(VkCommandBuffer commands, uint32_t layer) const;

 private:
  TargetDesc desc_;
  Image color_;                  // rendered into: multisampled when desc_.samples > 1
  std::optional<Image> resolve_;  // with MSAA only
  Image depth_;
  Device* device_ = nullptr;
  mutable std::unique_ptr<OffscreenTarget> layer_scratch_;  // one layer, for begin_rendering_layer
};

// Copies output() to the host (after the frames that drew it have finished). A stereo target
// comes back side by side, layer 0 (the left eye) on the left, as simxr's capture lays it out.
RgbaImage read_rgba8(Device& device, const OffscreenTarget& target);
// One layer of output() (throws std::out_of_range past the last).
RgbaImage read_rgba8_layer(Device& device, const OffscreenTarget& target, uint32_t layer);

}  // namespace mesen::render
