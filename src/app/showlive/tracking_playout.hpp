// A seat's tracking as the studio plays it on the real clock: the participant's messages arrive
// unevenly (network jitter, loss), so the studio plays them through the same adaptive jitter buffer
// the participants play the seats' states through (net::JitterBuffer: two intervals behind the
// newest, more with measured jitter, at most 100 ms; interpolated, briefly extrapolated over a
// gap, then held). On the virtual clock the show goes in step and plays the newest instead.
#pragma once

#include <cstdint>
#include <optional>

#include "mesen/net/jitter_buffer.hpp"
#include "mesen/net/messages.hpp"

namespace mesen::app {

// Between two tracking messages (showlive/blend.hpp's rules); u > 1 carries the grips and head
// position on along the step. Triggers and squeezes straight, buttons and the scale the nearer's.
net::Tracking blend_tracking(const net::Tracking& a, const net::Tracking& b, double u);

class TrackingPlayout {
 public:
  TrackingPlayout();
  // The seat's newest tracking, seen at arrived_s (the studio's clock, seconds): taken once per
  // message (the same message again is ignored).
  void offer(const net::Tracking& tracking, double arrived_s);
  // What to play at now_s (the studio's clock): none before the first message.
  std::optional<net::Tracking> at(double now_s);
  double delay_s() const { return buffer_.delay_s(); }
  uint64_t held() const { return held_; }  // ticks played as the last message held (a long gap)

 private:
  net::JitterBuffer<net::Tracking> buffer_;
  std::optional<uint32_t> last_ticks_;
  uint64_t held_ = 0;
};

}  // namespace mesen::app
