// Pins the movement profiles and timings (GAZE_MODEL.md §4 dynamics, §5 main-sequence figures).
#include <cmath>

#include <gtest/gtest.h>

#include "mesen/gaze/motion.hpp"
#include "mesen/gaze/preset.hpp"

namespace mesen::gaze {
namespace {

// Flash & Hogan 1985: x(τ) = 10τ³ − 15τ⁴ + 6τ⁵.
double ref_min_jerk(double t) { return 10 * t * t * t - 15 * t * t * t * t + 6 * t * t * t * t * t; }

TEST(Motion, MinimumJerkEndpointsAndMidpoint) {
  EXPECT_DOUBLE_EQ(minimum_jerk(0.0), 0.0);
  EXPECT_DOUBLE_EQ(minimum_jerk(1.0), 1.0);
  EXPECT_NEAR(minimum_jerk(0.5), 0.5, 1e-12);
  EXPECT_NEAR(minimum_jerk(0.25), 0.103515625, 1e-12);  // 10/64 − 15/256 + 6/1024
  EXPECT_DOUBLE_EQ(minimum_jerk(-0.3), 0.0);
  EXPECT_DOUBLE_EQ(minimum_jerk(1.7), 1.0);
}

TEST(Motion, MinimumJerkMatchesFlashAndHogan) {
  for (int i = 0; i <= 1000; ++i) {
    const double t = i / 1000.0;
    ASSERT_NEAR(minimum_jerk(t), ref_min_jerk(t), 1e-12) << t;
  }
}

TEST(Motion, MinimumJerkIsMonotoneSymmetricAndFlatAtBothEnds) {
  double previous = 0.0;
  for (int i = 1; i <= 1000; ++i) {
    const double t = i / 1000.0;
    const double x = minimum_jerk(t);
    ASSERT_GE(x, previous) << t;
    ASSERT_NEAR(x + minimum_jerk(1.0 - t), 1.0, 1e-12) << t;
    previous = x;
  }
  const double h = 1e-4;
  EXPECT_LT(minimum_jerk(h) / h, 1e-6);                // zero velocity at the start
  EXPECT_LT((1.0 - minimum_jerk(1.0 - h)) / h, 1e-6);  // and at the end
  // Peak slope at the middle: 30 τ² (1 − τ)² = 1.875.
  EXPECT_NEAR((minimum_jerk(0.5 + h) - minimum_jerk(0.5 - h)) / (2 * h), 1.875, 1e-6);
}

TEST(Motion, SaccadeDurationFollowsTheMainSequence) {
  const Dynamics dyn;  // 25 ms + 2.4 ms/° (GAZE_MODEL.md §5)
  EXPECT_DOUBLE_EQ(saccade_duration_ms(10.0, dyn), 25.0 + 24.0);
  EXPECT_DOUBLE_EQ(saccade_duration_ms(-10.0, dyn), 49.0);
  EXPECT_DOUBLE_EQ(saccade_duration_ms(0.0, dyn), 25.0);
  EXPECT_NEAR(saccade_duration_ms(40.0, dyn), 121.0, 1e-12);
  Dynamics slow = dyn;
  slow.saccade_base_ms = 30.0;
  slow.saccade_ms_per_deg = 2.7;
  EXPECT_NEAR(saccade_duration_ms(20.0, slow), 84.0, 1e-12);
}

TEST(Motion, HeadDurationIsBasePlusPerDegree) {
  const Dynamics dyn;
  EXPECT_DOUBLE_EQ(head_duration_ms(0.0, dyn), dyn.head_base_ms);
  EXPECT_NEAR(head_duration_ms(30.0, dyn), dyn.head_base_ms + 30.0 * dyn.head_ms_per_deg, 1e-12);
  EXPECT_NEAR(head_duration_ms(-30.0, dyn), dyn.head_base_ms + 30.0 * dyn.head_ms_per_deg, 1e-12);
  EXPECT_GT(head_duration_ms(20.0, dyn), saccade_duration_ms(20.0, dyn));  // the head is slower
}

TEST(Motion, MainSequencePeakVelocity) {
  EXPECT_NEAR(main_sequence_peak_velocity_deg_s(0.0), 0.0, 1e-12);
  EXPECT_NEAR(main_sequence_peak_velocity_deg_s(7.8), 473.0 * (1.0 - std::exp(-1.0)), 1e-9);
  EXPECT_NEAR(main_sequence_peak_velocity_deg_s(-7.8), 473.0 * (1.0 - std::exp(-1.0)), 1e-9);
  EXPECT_NEAR(main_sequence_peak_velocity_deg_s(200.0), 473.0, 1e-6);
}

TEST(Motion, MinimumJerkPeakVelocityIsPeakSlopeTimesAmplitudeOverDuration) {
  EXPECT_NEAR(minimum_jerk_peak_velocity_deg_s(10.0, 100.0), 187.5, 1e-9);
  EXPECT_NEAR(minimum_jerk_peak_velocity_deg_s(-10.0, 100.0), 187.5, 1e-9);
  EXPECT_DOUBLE_EQ(minimum_jerk_peak_velocity_deg_s(10.0, 0.0), 0.0);
  // A movement sampled finely peaks at that velocity.
  const Movement m{{0.0, 0.0}, 0.0, 0.1};
  const double h = 1e-6;
  const double v = (m.at(0.05 + h, {10.0, 0.0}).yaw_deg - m.at(0.05 - h, {10.0, 0.0}).yaw_deg) / (2 * h);
  EXPECT_NEAR(v, 187.5, 1e-3);
}

TEST(Motion, MovementGoesFromStartToAMovingGoal) {
  const Movement m{{2.0, -1.0}, 1.0, 0.5};
  EXPECT_DOUBLE_EQ(m.at(0.9, {10.0, 3.0}).yaw_deg, 2.0);  // not begun
  EXPECT_DOUBLE_EQ(m.at(0.9, {10.0, 3.0}).pitch_deg, -1.0);
  const Angles2 mid = m.at(1.25, {10.0, 3.0});
  EXPECT_NEAR(mid.yaw_deg, 6.0, 1e-12);
  EXPECT_NEAR(mid.pitch_deg, 1.0, 1e-12);
  const Angles2 moved = m.at(1.25, {20.0, 3.0});  // the goal moved: halfway to where it is now
  EXPECT_NEAR(moved.yaw_deg, 11.0, 1e-12);
  const Angles2 end = m.at(1.6, {20.0, 3.0});
  EXPECT_DOUBLE_EQ(end.yaw_deg, 20.0);
  EXPECT_DOUBLE_EQ(end.pitch_deg, 3.0);
  EXPECT_FALSE(m.done(1.49));
  EXPECT_TRUE(m.done(1.5));
  const Movement instant{{0.0, 0.0}, 1.0, 0.0};
  EXPECT_DOUBLE_EQ(instant.at(0.99, {5.0, 5.0}).yaw_deg, 0.0);
  EXPECT_DOUBLE_EQ(instant.at(1.0, {5.0, 5.0}).yaw_deg, 5.0);
}

TEST(Motion, ClampToEyeRange) {
  const Dynamics dyn;  // ±55° yaw (Guitton & Volle 1987), 40° up, 50° down
  const Angles2 inside = clamp_to_eye_range({30.0, -20.0}, dyn);
  EXPECT_DOUBLE_EQ(inside.yaw_deg, 30.0);
  EXPECT_DOUBLE_EQ(inside.pitch_deg, -20.0);
  EXPECT_DOUBLE_EQ(clamp_to_eye_range({70.0, 0.0}, dyn).yaw_deg, 55.0);
  EXPECT_DOUBLE_EQ(clamp_to_eye_range({-70.0, 0.0}, dyn).yaw_deg, -55.0);
  EXPECT_DOUBLE_EQ(clamp_to_eye_range({0.0, 60.0}, dyn).pitch_deg, 40.0);
  EXPECT_DOUBLE_EQ(clamp_to_eye_range({0.0, -60.0}, dyn).pitch_deg, -50.0);
}

TEST(Motion, MagnitudeIsEuclideanInAngleSpace) {
  EXPECT_DOUBLE_EQ(magnitude_deg({3.0, 4.0}), 5.0);
  EXPECT_DOUBLE_EQ(magnitude_deg({-3.0, -4.0}), 5.0);
  const Angles2 d = Angles2{5.0, 1.0} - Angles2{2.0, 5.0};
  EXPECT_DOUBLE_EQ(magnitude_deg(d), 5.0);
  const Angles2 s = (Angles2{1.0, 2.0} + Angles2{3.0, 4.0}) * 0.5;
  EXPECT_DOUBLE_EQ(s.yaw_deg, 2.0);
  EXPECT_DOUBLE_EQ(s.pitch_deg, 3.0);
}

}  // namespace
}  // namespace mesen::gaze
