// A tracked device through losses: its own pose while tracked, the last one held for 2 s after a
// loss, then eased to the fallback within 0.5 s with no frame moving more than 5°, and eased back
// the same way on its return. 90 Hz frames, angles worked by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "mesen/show/tracked_pose.hpp"

namespace mesen::show {
namespace {

constexpr double kFrameS = 1.0 / 90.0;
constexpr double kPi = 3.14159265358979323846;

gaze::Pose yawed(double yaw_deg, glm::dvec3 position = {0.0, 1.0, 0.0}) {
  return {position, glm::angleAxis(yaw_deg * kPi / 180.0, glm::dvec3(0.0, 1.0, 0.0))};
}

double yaw_deg_of(const gaze::Pose& p) {
  const glm::dvec3 forward = p.orientation * glm::dvec3(0.0, 0.0, 1.0);
  return std::atan2(forward.x, forward.z) * 180.0 / kPi;
}

double step_deg(const gaze::Pose& a, const gaze::Pose& b) {
  return 2.0 * std::acos(std::min(1.0, std::abs(glm::dot(a.orientation, b.orientation)))) * 180.0 / kPi;
}

// Runs frames from t0 for seconds; returns the poses handed out, one a frame.
std::vector<gaze::Pose> run(TrackedPose& tracked, double& t, double seconds, const std::optional<gaze::Pose>& measured,
                            const gaze::Pose& fallback) {
  std::vector<gaze::Pose> out;
  for (double end = t + seconds - 1e-9; t < end; t += kFrameS) out.push_back(tracked.update(t, measured, fallback));
  return out;
}

TEST(TrackedPose, FollowsTheDeviceExactlyWhileTracked) {
  TrackedPose tracked;
  for (int k = 0; k < 10; ++k) {
    const gaze::Pose p = yawed(3.0 * k, {0.01 * k, 1.0, 0.0});
    const gaze::Pose out = tracked.update(k * kFrameS, p, yawed(0.0));
    EXPECT_EQ(out.position_m, p.position_m);
    EXPECT_EQ(out.orientation, p.orientation);
  }
  EXPECT_EQ(tracked.phase(), TrackingPhase::tracked);
}

TEST(TrackedPose, ALossHoldsTheLastPoseTwoSecondsThenEasesToTheFallbackInHalfASecond) {
  TrackedPose tracked;
  double t = 0.0;
  run(tracked, t, 1.0, yawed(60.0), yawed(0.0));
  const std::vector<gaze::Pose> held = run(tracked, t, 2.0 - kFrameS, std::nullopt, yawed(0.0));
  for (const gaze::Pose& p : held) EXPECT_NEAR(yaw_deg_of(p), 60.0, 1e-9);
  EXPECT_EQ(tracked.phase(), TrackingPhase::holding);
  // 60° to go in half a second: about 45 frames, none over 5°.
  std::vector<gaze::Pose> easing = run(tracked, t, 0.5 + 2 * kFrameS, std::nullopt, yawed(0.0));
  easing.insert(easing.begin(), held.back());
  double largest_step = 0.0;
  for (size_t i = 1; i < easing.size(); ++i) largest_step = std::max(largest_step, step_deg(easing[i - 1], easing[i]));
  EXPECT_LE(largest_step, 5.0 + 1e-9);
  EXPECT_GT(largest_step, 1.0);  // it did move, smoothly: 60° over ~45 frames peaks at ~2°
  EXPECT_NEAR(yaw_deg_of(easing.back()), 0.0, 1e-6);
  EXPECT_EQ(tracked.phase(), TrackingPhase::fallback);
  EXPECT_FALSE(tracked.tracked());
}

TEST(TrackedPose, TheFallbackIsFollowedAsItMoves) {
  TrackedPose tracked;
  double t = 0.0;
  run(tracked, t, 0.1, yawed(0.0), yawed(0.0));
  run(tracked, t, 3.0, std::nullopt, yawed(0.0));
  ASSERT_EQ(tracked.phase(), TrackingPhase::fallback);
  // The headset turns to 20°: the fallback torso follows, at most 5° a frame.
  const std::vector<gaze::Pose> follow = run(tracked, t, 0.1, std::nullopt, yawed(20.0));
  EXPECT_NEAR(yaw_deg_of(follow[0]), 5.0, 1e-6);
  EXPECT_NEAR(yaw_deg_of(follow.back()), 20.0, 1e-6);
}

TEST(TrackedPose, TheReturnEasesBackWithoutAJumpAndThenTracks) {
  TrackedPose tracked;
  double t = 0.0;
  run(tracked, t, 0.5, yawed(0.0), yawed(0.0));
  run(tracked, t, 3.0, std::nullopt, yawed(0.0));
  ASSERT_EQ(tracked.phase(), TrackingPhase::fallback);
  // The device comes back at 90°.
  const std::vector<gaze::Pose> back = run(tracked, t, 0.5 + 2 * kFrameS, yawed(90.0), yawed(0.0));
  double largest_step = step_deg(yawed(0.0), back.front());
  for (size_t i = 1; i < back.size(); ++i) largest_step = std::max(largest_step, step_deg(back[i - 1], back[i]));
  EXPECT_LE(largest_step, 5.0 + 1e-9);
  EXPECT_TRUE(tracked.tracked());
  EXPECT_EQ(tracked.phase(), TrackingPhase::tracked);
  EXPECT_NEAR(yaw_deg_of(back.back()), 90.0, 1e-6);
  const gaze::Pose now = tracked.update(t, yawed(91.0), yawed(0.0));
  EXPECT_NEAR(yaw_deg_of(now), 91.0, 1e-9);  // tracking again, exactly
}

TEST(TrackedPose, ALargeJumpAtALowFrameRateTakesLongerRatherThanStepping) {
  TrackedPose tracked;
  // 10 Hz: half a second is 5 frames; 170° cannot be done in 5 steps of 5°.
  double t = 0.0;
  for (; t < 1.0; t += 0.1) tracked.update(t, yawed(170.0), yawed(0.0));
  for (; t < 3.05; t += 0.1) tracked.update(t, std::nullopt, yawed(0.0));
  gaze::Pose previous = tracked.update(t, std::nullopt, yawed(0.0));
  int frames = 0;
  while (tracked.phase() != TrackingPhase::fallback && frames < 100) {
    t += 0.1;
    const gaze::Pose p = tracked.update(t, std::nullopt, yawed(0.0));
    EXPECT_LE(step_deg(previous, p), 5.0 + 1e-9) << "frame " << frames;
    previous = p;
    ++frames;
  }
  EXPECT_EQ(tracked.phase(), TrackingPhase::fallback);
  EXPECT_GE(frames, 30);  // about 170 / 5 frames
}

TEST(TrackedPose, ABriefLossIsHeldAndTheReturnEasedNotJumped) {
  TrackedPose tracked;
  double t = 0.0;
  run(tracked, t, 0.5, yawed(0.0), yawed(-40.0));
  run(tracked, t, 0.5, std::nullopt, yawed(-40.0));  // under the 2 s hold: nothing moves
  EXPECT_EQ(tracked.phase(), TrackingPhase::holding);
  // It comes back 30° further on (the arm moved while hidden): eased, not jumped.
  const gaze::Pose first = tracked.update(t, yawed(30.0), yawed(-40.0));
  EXPECT_LE(step_deg(yawed(0.0), first), 5.0 + 1e-9);
  EXPECT_EQ(tracked.phase(), TrackingPhase::easing_to_tracked);
}

TEST(TrackedPose, PositionStepsAreLimitedToo) {
  TrackedPose tracked;
  double t = 0.0;
  run(tracked, t, 0.2, yawed(0.0, {0.0, 1.0, 0.0}), yawed(0.0));
  run(tracked, t, 2.0, std::nullopt, yawed(0.0, {0.0, 0.5, 0.0}));  // the hold
  gaze::Pose previous = tracked.update(t, std::nullopt, yawed(0.0, {0.0, 0.5, 0.0}));
  for (int k = 0; k < 60; ++k) {
    t += kFrameS;
    const gaze::Pose p = tracked.update(t, std::nullopt, yawed(0.0, {0.0, 0.5, 0.0}));
    EXPECT_LE(glm::length(p.position_m - previous.position_m), 0.05 + 1e-12);
    previous = p;
  }
  EXPECT_NEAR(previous.position_m.y, 0.5, 1e-9);
}

}  // namespace
}  // namespace mesen::show
