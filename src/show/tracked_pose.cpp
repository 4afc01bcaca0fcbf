#include "mesen/show/tracked_pose.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/quaternion.hpp>

namespace mesen::show {
namespace {

constexpr double kRadPerDeg = 3.14159265358979323846 / 180.0;
// A phase's time is up to a nanosecond early: frame times are summed in floating point.
constexpr double kTimeSlackS = 1e-9;

// The angle between two orientations [rad], 0 … π.
double angle_between(const glm::dquat& a, const glm::dquat& b) {
  const double d = std::min(1.0, std::abs(glm::dot(a, b)));
  return 2.0 * std::acos(d);
}


// Smooth start and end: the ease's weight at u ∈ [0, 1].
double smoothstep(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3.0 - 2.0 * u);
}

// target, or the pose as far towards it from previous as one frame may go.
gaze::Pose limit_step(const gaze::Pose& previous, const gaze::Pose& target, const LossEasing& e) {
  const double angle = angle_between(previous.orientation, target.orientation);
  const double max_angle = e.max_step_deg * kRadPerDeg;
  gaze::Pose out = target;
  if (angle > max_angle) out.orientation = gaze::slerp_short(previous.orientation, target.orientation, max_angle / angle);
  const glm::dvec3 move = target.position_m - previous.position_m;
  const double distance = glm::length(move);
  if (distance > e.max_step_m) out.position_m = previous.position_m + move * (e.max_step_m / distance);
  return out;
}

bool same(const gaze::Pose& a, const gaze::Pose& b) {
  return glm::length(a.position_m - b.position_m) < 1e-6 && angle_between(a.orientation, b.orientation) < 1e-6;
}

}  // namespace

TrackedPose::TrackedPose(LossEasing easing) : easing_(easing) {}

void TrackedPose::start(TrackingPhase phase, double now_s) {
  phase_ = phase;
  phase_start_s_ = now_s;
  from_ = output_;
}

gaze::Pose TrackedPose::eased(double now_s, const gaze::Pose& to) const {
  const double u = easing_.ease_s > 0.0 ? (now_s - phase_start_s_ + kTimeSlackS) / easing_.ease_s : 1.0;
  return limit_step(output_, gaze::blend_pose(from_, to, smoothstep(u)), easing_);
}

gaze::Pose TrackedPose::update(double now_s, const std::optional<gaze::Pose>& measured, const gaze::Pose& fallback) {
  if (!started_) {  // the first frame: no pose to ease from
    started_ = true;
    output_ = measured.value_or(fallback);
    phase_ = measured ? TrackingPhase::tracked : TrackingPhase::fallback;
    phase_start_s_ = now_s;
    return output_;
  }
  if (measured) {
    if (phase_ == TrackingPhase::holding || phase_ == TrackingPhase::easing_to_fallback ||
        phase_ == TrackingPhase::fallback)
      start(TrackingPhase::easing_to_tracked, now_s);
    if (phase_ == TrackingPhase::easing_to_tracked) {
      output_ = eased(now_s, *measured);
      if (now_s - phase_start_s_ + kTimeSlackS >= easing_.ease_s && same(output_, *measured))
        phase_ = TrackingPhase::tracked;
    } else {
      output_ = *measured;
    }
    return output_;
  }
  // Lost: hold, then ease to the fallback and follow it.
  if (phase_ == TrackingPhase::tracked || phase_ == TrackingPhase::easing_to_tracked)
    start(TrackingPhase::holding, now_s);
  if (phase_ == TrackingPhase::holding && now_s - phase_start_s_ + kTimeSlackS >= easing_.hold_s)
    start(TrackingPhase::easing_to_fallback, now_s);
  if (phase_ == TrackingPhase::easing_to_fallback) {
    output_ = eased(now_s, fallback);
    if (now_s - phase_start_s_ + kTimeSlackS >= easing_.ease_s && same(output_, fallback))
      phase_ = TrackingPhase::fallback;
  } else if (phase_ == TrackingPhase::fallback) {
    output_ = limit_step(output_, fallback, easing_);  // the fallback moves (the headset's yaw)
  }
  return output_;
}

}  // namespace mesen::show
