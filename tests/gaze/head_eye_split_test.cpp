// Pins the paper's head-eye split (GAZE_MODEL.md §1) at every breakpoint and against a reference
// written here from the printed table.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "mesen/gaze/head_eye_split.hpp"

namespace mesen::gaze {
namespace {

constexpr double kTol = 1e-9;

// GAZE_MODEL.md §1 step 2, transcribed from the table (the value at exactly 130° is left to the
// implementation: the table lists both rows there).
double ref_d_ex(double v, double alpha) {
  if (v <= 15.0) return alpha;
  if (v <= 30.0) return alpha * (30.0 - v) / 15.0;
  return 0.0;
}
double ref_d_hx(double v, double alpha, double beta) {
  if (v <= 50.0) return beta * (1.0 - ref_d_ex(v, alpha));
  if (v <= 130.0) return beta * (1.0 - ((v - 50.0) / 2.0) / 80.0);
  return 0.0;
}
double ref_d_ey(double v, double alpha) {
  if (v <= 10.0) return alpha;
  if (v <= 20.0) return alpha * (20.0 - v) / 10.0;
  return 0.0;
}
double ref_d_hy(double v, double alpha, double beta) { return beta * (1.0 - ref_d_ey(v, alpha)); }

struct Personality2 {
  double alpha;
  double beta;
};
const std::vector<Personality2> kPersonalities = {
    {1.0, 1.0}, {0.6, 0.8}, {0.3, 0.5}, {0.0, 1.0}, {1.0, 0.0}};

TEST(HeadEyeSplit, EyesTakeAllBelow15Degrees) {
  for (double v : {0.0, 0.5, 7.5, 14.999, 15.0, -3.0, -15.0}) {
    const HeadEyeSplit s = split_gaze(v, 0.0, 1.0, 1.0);
    EXPECT_NEAR(s.eye_yaw_deg, v, kTol) << v;
    EXPECT_NEAR(s.head_yaw_deg, 0.0, kTol) << v;
  }
}

TEST(HeadEyeSplit, BelowFifteenTheHeadTakesBetaOfWhatTheEyesLeave) {
  // α = 0.6, β = 0.8: eyes 0.6 V, head 0.8 · 0.4 V.
  for (double v : {4.0, -12.0, 15.0}) {
    const HeadEyeSplit s = split_gaze(v, 0.0, 0.6, 0.8);
    EXPECT_NEAR(s.eye_yaw_deg, 0.6 * v, kTol);
    EXPECT_NEAR(s.head_yaw_deg, 0.32 * v, kTol);
  }
}

TEST(HeadEyeSplit, EyeYawShareFallsLinearlyFrom15To30) {
  for (const auto& p : kPersonalities) {
    EXPECT_NEAR(eye_ratio_yaw(15.0, p.alpha), p.alpha, kTol);
    EXPECT_NEAR(eye_ratio_yaw(18.0, p.alpha), 0.8 * p.alpha, kTol);
    EXPECT_NEAR(eye_ratio_yaw(22.5, p.alpha), 0.5 * p.alpha, kTol);
    EXPECT_NEAR(eye_ratio_yaw(30.0, p.alpha), 0.0, kTol);
    EXPECT_NEAR(eye_ratio_yaw(30.0 + 1e-9, p.alpha), 0.0, kTol);
    EXPECT_NEAR(eye_ratio_yaw(75.0, p.alpha), 0.0, kTol);
  }
}

TEST(HeadEyeSplit, HeadYawTakesBetaBetween30And50) {
  for (const auto& p : kPersonalities)
    for (double v : {30.0, 35.0, 42.0, 50.0})
      EXPECT_NEAR(head_ratio_yaw(v, p.alpha, p.beta), p.beta, kTol) << v;
}

TEST(HeadEyeSplit, HeadYawShareFallsFrom50To130) {
  for (const auto& p : kPersonalities) {
    EXPECT_NEAR(head_ratio_yaw(50.0, p.alpha, p.beta), p.beta, kTol);
    EXPECT_NEAR(head_ratio_yaw(90.0, p.alpha, p.beta), 0.75 * p.beta, kTol);   // 1 − 20/80
    EXPECT_NEAR(head_ratio_yaw(110.0, p.alpha, p.beta), 0.625 * p.beta, kTol);  // 1 − 30/80
    EXPECT_NEAR(head_ratio_yaw(130.0 - 1e-9, p.alpha, p.beta), 0.5 * p.beta, kTol);
  }
}

TEST(HeadEyeSplit, HeadYawJumpsFromHalfBetaToZeroJustPast130) {
  for (const auto& p : kPersonalities) {
    EXPECT_NEAR(head_ratio_yaw(129.99, p.alpha, p.beta), p.beta * (1.0 - 79.99 / 160.0), kTol);
    EXPECT_NEAR(head_ratio_yaw(130.0 + 1e-9, p.alpha, p.beta), 0.0, kTol);
    EXPECT_NEAR(head_ratio_yaw(130.01, p.alpha, p.beta), 0.0, kTol);
    EXPECT_NEAR(head_ratio_yaw(180.0, p.alpha, p.beta), 0.0, kTol);
    const HeadEyeSplit before = split_gaze(-129.99, 0.0, p.alpha, p.beta);
    const HeadEyeSplit after = split_gaze(-130.01, 0.0, p.alpha, p.beta);
    EXPECT_NEAR(before.head_yaw_deg, -129.99 * p.beta * (1.0 - 79.99 / 160.0), kTol);
    EXPECT_NEAR(after.head_yaw_deg, 0.0, kTol);
    EXPECT_NEAR(after.eye_yaw_deg, 0.0, kTol);
  }
}

TEST(HeadEyeSplit, HeadYawAt130IsOneOfTheTwoPrintedRows) {
  // The table lists |V_x| = 130 in both the 0.5β row and the 0 row.
  const double d = head_ratio_yaw(130.0, 1.0, 0.8);
  EXPECT_TRUE(std::fabs(d - 0.4) < kTol || std::fabs(d) < kTol) << d;
}

TEST(HeadEyeSplit, EyePitchShareBreakpointsAt10And20) {
  for (const auto& p : kPersonalities) {
    EXPECT_NEAR(eye_ratio_pitch(0.0, p.alpha), p.alpha, kTol);
    EXPECT_NEAR(eye_ratio_pitch(10.0, p.alpha), p.alpha, kTol);
    EXPECT_NEAR(eye_ratio_pitch(12.5, p.alpha), 0.75 * p.alpha, kTol);
    EXPECT_NEAR(eye_ratio_pitch(15.0, p.alpha), 0.5 * p.alpha, kTol);
    EXPECT_NEAR(eye_ratio_pitch(20.0, p.alpha), 0.0, kTol);
    EXPECT_NEAR(eye_ratio_pitch(60.0, p.alpha), 0.0, kTol);
  }
}

TEST(HeadEyeSplit, HeadPitchIsBetaTimesWhatTheEyesLeaveAtAllAngles) {
  for (const auto& p : kPersonalities)
    for (double v : {0.0, 5.0, 10.0, 15.0, 20.0, 45.0, 89.0})
      EXPECT_NEAR(head_ratio_pitch(v, p.alpha, p.beta), p.beta * (1.0 - ref_d_ey(v, p.alpha)), kTol)
          << v;
  // No jump in pitch: past 20° the head takes β of all of it.
  EXPECT_NEAR(head_ratio_pitch(20.0, 0.6, 0.8), 0.8, kTol);
  EXPECT_NEAR(head_ratio_pitch(70.0, 0.6, 0.8), 0.8, kTol);
}

TEST(HeadEyeSplit, WorkedValuesOfGazeModel) {
  struct Worked {
    double v, eyes, head;
  };
  const Worked worked[] = {
      {10.0, 10.0, 0.0}, {20.0, 40.0 / 3.0, 20.0 / 3.0}, {40.0, 0.0, 40.0}, {90.0, 0.0, 67.5},
      {140.0, 0.0, 0.0}};
  for (const Worked& w : worked) {
    for (double sign : {1.0, -1.0}) {
      const HeadEyeSplit s = split_gaze(sign * w.v, 0.0, 1.0, 1.0);
      EXPECT_NEAR(s.eye_yaw_deg, sign * w.eyes, kTol) << sign * w.v;
      EXPECT_NEAR(s.head_yaw_deg, sign * w.head, kTol) << sign * w.v;
      EXPECT_NEAR(s.eye_pitch_deg, 0.0, kTol);
      EXPECT_NEAR(s.head_pitch_deg, 0.0, kTol);
    }
  }
}

TEST(HeadEyeSplit, SignOfTheShiftIsKept) {
  for (const auto& p : kPersonalities)
    for (double v : {3.0, 17.0, 33.0, 77.0, 125.0}) {
      const HeadEyeSplit pos = split_gaze(v, v / 3.0, p.alpha, p.beta);
      const HeadEyeSplit neg = split_gaze(-v, -v / 3.0, p.alpha, p.beta);
      EXPECT_NEAR(neg.eye_yaw_deg, -pos.eye_yaw_deg, kTol);
      EXPECT_NEAR(neg.head_yaw_deg, -pos.head_yaw_deg, kTol);
      EXPECT_NEAR(neg.eye_pitch_deg, -pos.eye_pitch_deg, kTol);
      EXPECT_NEAR(neg.head_pitch_deg, -pos.head_pitch_deg, kTol);
      const HeadEyeSplit mixed = split_gaze(-v, v / 3.0, p.alpha, p.beta);  // up and to the right
      EXPECT_NEAR(mixed.eye_yaw_deg, -pos.eye_yaw_deg, kTol);
      EXPECT_NEAR(mixed.eye_pitch_deg, pos.eye_pitch_deg, kTol);
    }
}

TEST(HeadEyeSplit, ExtremePersonalities) {
  // α = 0: the eyes never move; α = 1, β = 0: the head never moves.
  for (double v : {5.0, 25.0, 45.0, -70.0}) {
    const HeadEyeSplit head_only = split_gaze(v, v / 2.0, 0.0, 1.0);
    EXPECT_NEAR(head_only.eye_yaw_deg, 0.0, kTol);
    EXPECT_NEAR(head_only.eye_pitch_deg, 0.0, kTol);
    if (std::fabs(v) <= 50.0) {
      EXPECT_NEAR(head_only.head_yaw_deg, v, kTol);
    }
    EXPECT_NEAR(head_only.head_pitch_deg, v / 2.0, kTol);
    const HeadEyeSplit eyes_only = split_gaze(v, v / 2.0, 1.0, 0.0);
    EXPECT_NEAR(eyes_only.head_yaw_deg, 0.0, kTol);
    EXPECT_NEAR(eyes_only.head_pitch_deg, 0.0, kTol);
  }
}

TEST(HeadEyeSplit, YawAndPitchAreSplitIndependently) {
  const SplitRatios a = split_ratios(22.0, 0.0, 0.6, 0.8);
  const SplitRatios b = split_ratios(22.0, 17.0, 0.6, 0.8);
  EXPECT_EQ(a.eye_x, b.eye_x);
  EXPECT_EQ(a.head_x, b.head_x);
  const SplitRatios c = split_ratios(100.0, 17.0, 0.6, 0.8);
  EXPECT_EQ(b.eye_y, c.eye_y);
  EXPECT_EQ(b.head_y, c.head_y);
}

TEST(HeadEyeSplit, MatchesThePrintedTableOverADenseSweep) {
  int checked = 0;
  for (const auto& p : kPersonalities) {
    for (int i = -3600; i <= 3600; ++i) {
      const double yaw = i * 0.05;     // −180 … 180 in 0.05° steps
      const double pitch = i * 0.025;  // −90 … 90
      if (std::fabs(std::fabs(yaw) - 130.0) < 1e-6) continue;  // see HeadYawAt130…
      const double ay = std::fabs(yaw);
      const double ap = std::fabs(pitch);
      const SplitRatios r = split_ratios(yaw, pitch, p.alpha, p.beta);
      ASSERT_NEAR(r.eye_x, ref_d_ex(ay, p.alpha), kTol) << yaw;
      ASSERT_NEAR(r.head_x, ref_d_hx(ay, p.alpha, p.beta), kTol) << yaw;
      ASSERT_NEAR(r.eye_y, ref_d_ey(ap, p.alpha), kTol) << pitch;
      ASSERT_NEAR(r.head_y, ref_d_hy(ap, p.alpha, p.beta), kTol) << pitch;
      const HeadEyeSplit s = split_gaze(yaw, pitch, p.alpha, p.beta);
      ASSERT_NEAR(s.eye_yaw_deg, ref_d_ex(ay, p.alpha) * yaw, kTol) << yaw;
      ASSERT_NEAR(s.head_yaw_deg, ref_d_hx(ay, p.alpha, p.beta) * yaw, kTol) << yaw;
      ASSERT_NEAR(s.eye_pitch_deg, ref_d_ey(ap, p.alpha) * pitch, kTol) << pitch;
      ASSERT_NEAR(s.head_pitch_deg, ref_d_hy(ap, p.alpha, p.beta) * pitch, kTol) << pitch;
      ++checked;
    }
  }
  EXPECT_GT(checked, 5 * 7000);
}

TEST(HeadEyeSplit, RatiosAreContinuousExceptAt130) {
  // Each branch of the table meets the next at 15, 30, 50 (yaw) and 10, 20 (pitch).
  const double eps = 1e-7;
  for (const auto& p : kPersonalities) {
    for (double b : {15.0, 30.0, 50.0}) {
      EXPECT_NEAR(eye_ratio_yaw(b - eps, p.alpha), eye_ratio_yaw(b + eps, p.alpha), 1e-6) << b;
      EXPECT_NEAR(head_ratio_yaw(b - eps, p.alpha, p.beta), head_ratio_yaw(b + eps, p.alpha, p.beta),
                  1e-6)
          << b;
    }
    for (double b : {10.0, 20.0}) {
      EXPECT_NEAR(eye_ratio_pitch(b - eps, p.alpha), eye_ratio_pitch(b + eps, p.alpha), 1e-6) << b;
      EXPECT_NEAR(head_ratio_pitch(b - eps, p.alpha, p.beta),
                  head_ratio_pitch(b + eps, p.alpha, p.beta), 1e-6)
          << b;
    }
  }
}

}  // namespace
}  // namespace mesen::gaze
