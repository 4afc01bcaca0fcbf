// The one shadowing light's depth map: a D32 image drawn each frame from the shadowing light
// (shadow_fit.hpp) before the views, then sampled by the lit, PBR and MToon shaders through a
// comparison sampler (each tap a bilinear 2×2 PCF; shaders/light.glsl takes 3×3 or one), and a
// second one that keeps what static geometry casts.
#pragma once

#include "mesen/render/device.hpp"
#include "mesen/render/handles.hpp"
#include "mesen/render/resources.hpp"

namespace mesen::render {

class ShadowMap {
 public:
  static constexpr VkFormat format = VK_FORMAT_D32_SFLOAT;
  // 2048² over a talk-show set about 8 m across: 4 mm texels, finer than a lavapipe 1080p
  // pixel there; 16 MiB.
  static constexpr uint32_t default_size_px = 2048;

  ShadowMap(Device& device, uint32_t size_px = default_size_px);

  uint32_t size_px() const { return size_px_; }
  VkImageView view() const { return image_.view.get(); }
  VkSampler sampler() const { return sampler_.get(); }
  // The layout the shaders read it in, between end_rendering and the next begin_rendering.
  static constexpr VkImageLayout read_layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;

  // Barrier (after the last frame's reads), vkCmdBeginRendering clearing depth to 1, viewport
  // and scissor; then the caller draws the casters.
  void begin_rendering(VkCommandBuffer commands) const;
  // vkCmdEndRendering and the barrier that makes the depth visible to fragment shaders.
  void end_rendering(VkCommandBuffer commands) const;

  // The static map: what the fixed casters (the set) leave, drawn only when they or the light's
  // projection change. begin/end_static_rendering draw it (cleared, then the fixed casters);
  // begin_rendering_over_static starts a frame's map as a copy of it instead of a clear, so the
  // frame draws only the moving casters over it.
  void begin_static_rendering(VkCommandBuffer commands) const;
  void end_static_rendering(VkCommandBuffer commands) const;
  void begin_rendering_over_static(VkCommandBuffer commands) const;

 private:
  uint32_t size_px_;
  Image image_;
  Image static_image_;  // in TRANSFER_SRC_OPTIMAL between its renderings
  UniqueSampler sampler_;

  void begin(VkCommandBuffer commands, VkImageView view, VkAttachmentLoadOp load) const;
};

}  // namespace mesen::render
