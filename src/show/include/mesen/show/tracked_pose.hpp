// A tracked device's pose as the body uses it, through losses (issue 12, "Losses"): while the
// device is tracked, its own pose; when it is lost, its last pose held for up to hold_s (a tracker
// behind the performer's arm for a moment should not move the avatar), then eased to a fallback
// the caller gives each frame (the torso from the headset's yaw, an arm at rest in the lap); when
// it returns, eased back from wherever the body part is. Every ease takes ease_s at the frame rate
// the show runs at, and no frame moves the pose by more than max_step_deg or max_step_m (a large
// jump at a low frame rate takes longer instead). Pure: time is the frame's, given in.
#pragma once

#include <optional>

#include "mesen/gaze/types.hpp"

namespace mesen::show {

struct LossEasing {
  double hold_s = 2.0;         // the last pose held this long after a loss
  double ease_s = 0.5;         // to the fallback, and back on the device's return
  double max_step_deg = 5.0;   // at most this much rotation a frame
  double max_step_m = 0.05;    // and this much translation
};

enum class TrackingPhase { tracked, holding, easing_to_fallback, fallback, easing_to_tracked };

class TrackedPose {
 public:
  explicit TrackedPose(LossEasing easing = {});

  // The body's pose of the device this frame. measured: the device's pose if tracked this frame;
  // fallback: where the body part goes without it. Frames' times must not go back.
  gaze::Pose update(double now_s, const std::optional<gaze::Pose>& measured, const gaze::Pose& fallback);

  TrackingPhase phase() const { return phase_; }
  bool tracked() const { return phase_ == TrackingPhase::tracked || phase_ == TrackingPhase::easing_to_tracked; }

 private:
  void start(TrackingPhase phase, double now_s);
  gaze::Pose eased(double now_s, const gaze::Pose& to) const;

  LossEasing easing_;
  TrackingPhase phase_ = TrackingPhase::fallback;  // until the device is first seen
  double phase_start_s_ = 0.0;
  gaze::Pose from_;    // where the current ease started
  gaze::Pose output_;  // the last pose handed out
  bool started_ = false;
};

}  // namespace mesen::show
