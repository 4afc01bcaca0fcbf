// A dissolve between two pictures of a frame: `from`'s picture laid over `onto`'s with the weight
// from_weight (1: all `from`, 0: `onto` unchanged), in linear light, into `onto` itself, after
// every view of the frame is drawn and before its readbacks (Renderer::render). The broadcast
// program's timed dissolve from the outgoing shot to the incoming one.
#pragma once

namespace mesen::render {

class OffscreenTarget;

struct Dissolve {
  const OffscreenTarget* from = nullptr;
  const OffscreenTarget* onto = nullptr;
  float from_weight = 0.0f;  // 0…1 (clamped)
};

}  // namespace mesen::render
