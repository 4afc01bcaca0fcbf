// The readback ring (frame_readback.hpp).
#include "mesen/render/frame_readback.hpp"

#include <stdexcept>
#include <string>

namespace mesen::render {

FrameReadback::FrameReadback(Device& device, const OffscreenTarget& target, uint32_t slots)
    : device_(&device), target_(&target) {
  if (slots == 0) throw std::invalid_argument("FrameReadback: a ring of 0 slots holds nothing");
  const TargetDesc& desc = target.desc();
  layer_bytes_ = VkDeviceSize(desc.width_px) * desc.height_px * 4;
  slots_.resize(slots);
  for (uint32_t i = 0; i < slots; ++i)
    slots_[i].staging = make_buffer(device, layer_bytes_ * desc.layers, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true,
                                    "readback slot " + std::to_string(i));
}

bool FrameReadback::record(VkCommandBuffer commands, uint64_t frame) {
  for (Slot& slot : slots_) {
    if (slot.state != Slot::State::free) continue;
    for (uint32_t layer = 0; layer < target_->desc().layers; ++layer)
      record_output_copy(commands, *target_, layer, slot.staging.get(), layer * layer_bytes_);
    slot.state = Slot::State::recorded;
    slot.frame = frame;
    return true;
  }
  ++dropped_;
  return false;
}

std::optional<FrameReadback::Picture> FrameReadback::take(uint64_t completed_frame) {
  Slot* oldest = nullptr;
  for (Slot& slot : slots_) {
    if (slot.state == Slot::State::taken) return std::nullopt;  // one out at a time
    if (slot.state == Slot::State::recorded && slot.frame <= completed_frame &&
        (oldest == nullptr || slot.frame < oldest->frame))
      oldest = &slot;
  }
  if (oldest == nullptr) return std::nullopt;
  invalidate_for_host_reads(*device_, oldest->staging);
  oldest->state = Slot::State::taken;
  const TargetDesc& desc = target_->desc();
  Picture p;
  p.frame = oldest->frame;
  p.width_px = desc.width_px;
  p.height_px = desc.height_px;
  p.layers = desc.layers;
  p.rgba = {static_cast<const uint8_t*>(oldest->staging.memory.mapped()), size_t(layer_bytes_ * desc.layers)};
  return p;
}

void FrameReadback::cancel(uint64_t frame) {
  for (Slot& slot : slots_)
    if (slot.state == Slot::State::recorded && slot.frame == frame) slot.state = Slot::State::free;
}

void FrameReadback::release() {
  for (Slot& slot : slots_)
    if (slot.state == Slot::State::taken) slot.state = Slot::State::free;
}

}  // namespace mesen::render
