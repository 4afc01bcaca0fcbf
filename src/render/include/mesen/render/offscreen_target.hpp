// An image to render into and read back: colour R8G8B8A8_SRGB and depth D32_SFLOAT at any size,
// optionally multisampled and resolved into a single-sample colour image. Bookworm's lavapipe
// has no headless surface, so CI renders here; HMD swapchain images come later the same way.
#pragma once

#include "mesen/render/device.hpp"
#include "mesen/render/resources.hpp"
#include "mesen/render/rgba_image.hpp"

#include <glm/vec4.hpp>

#include <optional>

namespace mesen::render {

struct TargetDesc {
  uint32_t width_px = 0;
  uint32_t height_px = 0;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;  // 1 or 4 (MSAA, resolved)
};

class OffscreenTarget {
 public:
  static constexpr VkFormat color_format = VK_FORMAT_R8G8B8A8_SRGB;
  static constexpr VkFormat depth_format = VK_FORMAT_D32_SFLOAT;

  // Throws when the device cannot render at this size or sample count.
  OffscreenTarget(Device& device, const TargetDesc& desc);

  const TargetDesc& desc() const { return desc_; }
  // The single-sample colour image that holds the finished picture (the resolve image with MSAA).
  const Image& output() const { return resolve_ ? *resolve_ : color_; }

  // Records the barriers into attachment layouts and vkCmdBeginRendering, clearing colour to
  // clear_linear (linear RGBA; the sRGB format encodes it) and depth to 1 (far).
  void begin_rendering(VkCommandBuffer commands, const glm::vec4& clear_linear) const;
  // Records vkCmdEndRendering and the barrier that leaves output() in TRANSFER_SRC_OPTIMAL, its
  // colour writes visible to transfers (readback, copies to swapchain images).
  void end_rendering(VkCommandBuffer commands) const;

 private:
  TargetDesc desc_;
  Image color_;                  // rendered into: multisampled when desc_.samples > 1
  std::optional<Image> resolve_;  // with MSAA only
  Image depth_;
};

// Copies output() to the host (after the frames that drew it have finished).
RgbaImage read_rgba8(Device& device, const OffscreenTarget& target);

}  // namespace mesen::render
