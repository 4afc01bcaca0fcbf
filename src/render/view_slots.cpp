// Per-pass view blocks in one uniform buffer (view_slots.hpp).
#include "view_slots.hpp"

#include <cstring>
#include <stdexcept>
#include <string>

namespace mesen::render {

GpuViews gpu_views(std::span<const View> views, uint32_t width_px, uint32_t height_px) {
  GpuViews g{};
  for (size_t i = 0; i < views.size() && i < 2; ++i) {
    const View& v = views[i];
    g.clip_from_world[i] = clip_from_view(v.fov, v.near_m, v.far_m) * view_from_world(v.world_from_view);
    g.camera_position_world[i] = glm::vec4(v.world_from_view.position_m, 1.0f);
  }
  g.viewport_px = glm::vec4(float(width_px), float(height_px), 0.0f, 0.0f);
  return g;
}

ViewSlots::ViewSlots(Device& device) {
  const VkDeviceSize align = device.properties().limits.minUniformBufferOffsetAlignment;
  stride_bytes_ = (sizeof(GpuViews) + align - 1) / align * align;
  buffer_ = make_buffer(device, stride_bytes_ * capacity, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, true, "view blocks");
}

uint32_t ViewSlots::write(uint32_t slot, const GpuViews& views) {
  if (slot >= capacity)
    throw std::length_error("Renderer::render: more than " + std::to_string(capacity) +
                            " render passes in one frame (views plus the shadow pass)");
  const VkDeviceSize offset = stride_bytes_ * slot;
  std::memcpy(static_cast<char*>(buffer_.memory.mapped()) + offset, &views, sizeof views);
  return static_cast<uint32_t>(offset);
}

}  // namespace mesen::render
