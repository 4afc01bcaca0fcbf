#include "showlive/tracking_playout.hpp"

#include "showlive/blend.hpp"

namespace mesen::app {

net::Tracking blend_tracking(const net::Tracking& a, const net::Tracking& b, double u) {
  const double clamped = std::clamp(u, 0.0, 1.0);
  net::Tracking t = u < 0.5 ? a : b;
  t.time_ticks = b.time_ticks;
  t.head = blend_optional(a.head, b.head, u, blend_pose);
  t.chest = blend_optional(a.chest, b.chest, clamped, slerp_short);
  t.left_grip = blend_optional(a.left_grip, b.left_grip, u, blend_pose);
  t.right_grip = blend_optional(a.right_grip, b.right_grip, u, blend_pose);
  for (size_t h = 0; h < 2; ++h) {
    t.trigger[h] = a.trigger[h] + (b.trigger[h] - a.trigger[h]) * clamped;
    t.squeeze[h] = a.squeeze[h] + (b.squeeze[h] - a.squeeze[h]) * clamped;
  }
  t.gaze_yaw_pitch_deg = blend_optional(a.gaze_yaw_pitch_deg, b.gaze_yaw_pitch_deg, clamped,
                                        [](const glm::dvec2& p, const glm::dvec2& q, double v) { return p + (q - p) * v; });
  return t;
}

TrackingPlayout::TrackingPlayout() : buffer_(blend_tracking) {}

void TrackingPlayout::offer(const net::Tracking& tracking, double arrived_s) {
  if (last_ticks_ && *last_ticks_ == tracking.time_ticks) return;
  last_ticks_ = tracking.time_ticks;
  buffer_.push(double(tracking.time_ticks) * 1e-4, arrived_s, tracking);
}

std::optional<net::Tracking> TrackingPlayout::at(double now_s) {
  net::Tracking out;
  const net::Playout how = buffer_.sample(now_s, out);
  if (how == net::Playout::empty) return std::nullopt;
  held_ += how == net::Playout::held ? 1 : 0;
  return out;
}

}  // namespace mesen::app
