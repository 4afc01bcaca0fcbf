// The view blocks of one frame (shaders/views.glsl): one slot per render pass in a host-visible
// uniform buffer, bound with a dynamic offset, so a pass's pipelines read its eyes' matrices by
// gl_ViewIndex and the push constants keep only what changes per draw.
#pragma once

#include "mesen/render/device.hpp"
#include "mesen/render/resources.hpp"
#include "mesen/render/view.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include <span>

namespace mesen::render {

// shaders/views.glsl's block (std140: mat4 arrays and vec4 arrays have no padding).
struct GpuViews {
  glm::mat4 clip_from_world[2];
  glm::vec4 camera_position_world[2];
  glm::vec4 viewport_px;
};

// The block for one pass drawing these views (one, or one per layer) into width × height.
GpuViews gpu_views(std::span<const View> views, uint32_t width_px, uint32_t height_px);

class ViewSlots {
 public:
  // Passes per frame: every view target and the shadow pass; a frame asking for more fails
  // with a message (a talk show has a handful of views).
  static constexpr uint32_t capacity = 64;

  explicit ViewSlots(Device& device);

  const Buffer& buffer() const { return buffer_; }
  VkDeviceSize slot_bytes() const { return sizeof(GpuViews); }  // the descriptor's range
  // Writes slot `slot` (< capacity) and returns its dynamic offset.
  uint32_t write(uint32_t slot, const GpuViews& views);
  void flush(Device& device) const { flush_host_writes(device, buffer_); }

 private:
  VkDeviceSize stride_bytes_ = 0;  // sizeof(GpuViews) rounded up to minUniformBufferOffsetAlignment
  Buffer buffer_;
};

}  // namespace mesen::render
