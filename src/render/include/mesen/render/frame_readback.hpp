// Reading a target's finished frames back to the host without waiting (the recorder's feed): a
// ring of persistent, mapped staging buffers. The renderer records each frame's copy into a free
// slot as part of that frame (Renderer::render's readbacks); the host takes a slot once the frame
// has finished on the GPU (Renderer::completed_frame), reads its pixels in place and releases it.
// Nothing waits: when every slot holds a frame not yet taken, that frame's copy is skipped and
// counted (dropped()), never blocking the render thread.
#pragma once

#include "mesen/render/device.hpp"
#include "mesen/render/offscreen_target.hpp"
#include "mesen/render/resources.hpp"

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace mesen::render {

class FrameReadback {
 public:
  // Setup: `slots` staging buffers of the target's size (all its layers, side by side in memory:
  // layer 0's rows, then layer 1's). Throws when slots is 0.
  FrameReadback(Device& device, const OffscreenTarget& target, uint32_t slots = 3);

  const OffscreenTarget& target() const { return *target_; }

  // The renderer, while recording frame `frame` after the target's passes: the copy into a free
  // slot. False when there is none (the frame is dropped and counted).
  bool record(VkCommandBuffer commands, uint64_t frame);

  struct Picture {
    uint64_t frame = 0;
    uint32_t width_px = 0, height_px = 0, layers = 1;
    std::span<const uint8_t> rgba;  // tightly packed, layer after layer; valid until release()
  };
  // The oldest recorded frame among those finished (frame ≤ completed_frame), or nothing yet.
  // One picture is out at a time: take again only after release().
  std::optional<Picture> take(uint64_t completed_frame);
  void release();
  // The renderer, when frame `frame` failed before it was submitted: its slot is free again.
  void cancel(uint64_t frame);

  uint64_t dropped() const { return dropped_; }
  uint32_t slot_count() const { return uint32_t(slots_.size()); }

 private:
  struct Slot {
    Buffer staging;
    enum class State { free, recorded, taken } state = State::free;
    uint64_t frame = 0;
  };
  Device* device_;
  const OffscreenTarget* target_;
  VkDeviceSize layer_bytes_ = 0;
  std::vector<Slot> slots_;
  uint64_t dropped_ = 0;
};

}  // namespace mesen::render
