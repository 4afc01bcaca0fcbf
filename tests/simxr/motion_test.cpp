// Motions: keyframe interpolation at and between samples (values worked out by hand), slerp along
// the shorter arc, velocities against central differences of the poses, and the idle model
// bounded, deterministic and breathing at its rate.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "motion.hpp"
#include "scenario_test_util.hpp"

namespace mesen::simxr::test {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double deg = pi / 180.0;

Motion two_keyframes(double yaw_a_deg, double yaw_b_deg) {
  Motion m;
  m.kind = Motion::Kind::keyframes;
  m.keyframes = {{0.0, {{0, 0, 0}, axis_angle({0, 1, 0}, yaw_a_deg * deg)}},
                 {2.0, {{2, 4, -6}, axis_angle({0, 1, 0}, yaw_b_deg * deg)}}};
  return m;
}

// Rotation angle between two orientations (the shorter way).
double angle_between(Quat a, Quat b) { return length(rotation_vector(b * conjugate(a))); }

void expect_near(Vec3 a, Vec3 b, double tolerance, const char* what) {
  EXPECT_NEAR(a.x, b.x, tolerance) << what;
  EXPECT_NEAR(a.y, b.y, tolerance) << what;
  EXPECT_NEAR(a.z, b.z, tolerance) << what;
}

TEST(Motion, EulerAnglesFollowTheDocumentedConvention) {
  // Yaw +90° turns the forward direction −Z to −X (a left turn seen from above).
  expect_near(rotate(from_yaw_pitch_roll(90 * deg, 0, 0), {0, 0, -1}), {-1, 0, 0}, 1e-12, "yaw");
  // Pitch +30° looks up: forward gains +Y = sin 30°.
  expect_near(rotate(from_yaw_pitch_roll(0, 30 * deg, 0), {0, 0, -1}), {0, 0.5, -std::sqrt(0.75)}, 1e-12, "pitch");
  // Roll +90° tilts the head's up (+Y) to −X: the top of the head goes left.
  expect_near(rotate(from_yaw_pitch_roll(0, 0, 90 * deg), {0, 1, 0}), {-1, 0, 0}, 1e-12, "roll");
}

TEST(Motion, KeyframesAtAndBetweenSamples) {
  const Motion m = two_keyframes(0, 90);
  // At the samples: exactly them.
  expect_near(position(evaluate(m, 0.0)), {0, 0, 0}, 1e-6, "t = 0");
  expect_near(position(evaluate(m, 2.0)), {2, 4, -6}, 1e-6, "t = 2");
  EXPECT_NEAR(orientation(evaluate(m, 2.0)).y, std::sin(45 * deg), 1e-6);
  // Halfway: the mean position, and 45° of yaw: (0, sin 22.5°, 0, cos 22.5°).
  const DevicePose mid = evaluate(m, 1.0);
  expect_near(position(mid), {1, 2, -3}, 1e-6, "t = 1");
  EXPECT_NEAR(orientation(mid).y, std::sin(22.5 * deg), 1e-6);
  EXPECT_NEAR(orientation(mid).w, std::cos(22.5 * deg), 1e-6);
  // A quarter of the way: 22.5°.
  EXPECT_NEAR(orientation(evaluate(m, 0.5)).y, std::sin(11.25 * deg), 1e-6);
  // Velocities of the segment: (2, 4, −6) m / 2 s, and 90° / 2 s about +Y.
  expect_near(linear(mid), {1, 2, -3}, 1e-6, "linear");
  expect_near(angular(mid), {0, 45 * deg, 0}, 1e-6, "angular");
}

TEST(Motion, KeyframesHoldAtTheEndsWithZeroVelocity) {
  const Motion m = two_keyframes(0, 90);
  expect_near(position(evaluate(m, -5.0)), {0, 0, 0}, 1e-6, "before");
  expect_near(position(evaluate(m, 100.0)), {2, 4, -6}, 1e-6, "after");
  expect_near(linear(evaluate(m, -5.0)), {0, 0, 0}, 0.0, "before");
  expect_near(linear(evaluate(m, 100.0)), {0, 0, 0}, 0.0, "after");
  expect_near(angular(evaluate(m, 100.0)), {0, 0, 0}, 0.0, "after");
  Motion one;
  one.kind = Motion::Kind::keyframes;
  one.keyframes = {{1.0, {{1, 2, 3}, {}}}};
  expect_near(position(evaluate(one, 0.0)), {1, 2, 3}, 1e-6, "single keyframe");
  expect_near(position(evaluate(one, 7.0)), {1, 2, 3}, 1e-6, "single keyframe");
}

TEST(Motion, SlerpTakesTheShorterArc) {
  // 170° to −170°: 20° through 180°, not 340° through 0°.
  const Motion m = two_keyframes(170, -170);
  const DevicePose mid = evaluate(m, 1.0);
  expect_near(rotate(orientation(mid), {0, 0, -1}), {0, 0, 1}, 1e-6, "faces +Z halfway");
  expect_near(angular(mid), {0, 10 * deg, 0}, 1e-6, "+20° in 2 s");
  // The same with the second quaternion negated (the same rotation, as a trace may hold it).
  Motion negated = m;
  Quat& q = negated.keyframes[1].pose.orientation;
  q = {-q.x, -q.y, -q.z, -q.w};
  EXPECT_NEAR(angle_between(orientation(evaluate(negated, 1.0)), orientation(mid)), 0.0, 1e-6);
  // slerp itself: constant rate, so a quarter of the way is a quarter of the angle.
  const Quat a = axis_angle({0, 0, 1}, 0.0);
  const Quat b = axis_angle({0, 0, 1}, 100 * deg);
  EXPECT_NEAR(angle_between(a, slerp(a, b, 0.25)), 25 * deg, 1e-12);
}

// Central differences of the poses at t, h apart, against the reported velocities.
void expect_velocity_matches_poses(const Motion& m, double t_s, double tolerance) {
  constexpr double h = 0.01;
  const DevicePose before = evaluate(m, t_s - h), now = evaluate(m, t_s), after = evaluate(m, t_s + h);
  const Vec3 fd_linear = (1.0 / (2 * h)) * (position(after) - position(before));
  const Vec3 fd_angular = (1.0 / (2 * h)) * rotation_vector(orientation(after) * conjugate(orientation(before)));
  expect_near(linear(now), fd_linear, tolerance, "linear");
  expect_near(angular(now), fd_angular, tolerance, "angular");
}

TEST(Motion, KeyframeVelocityIsTheDerivativeOfThePose) {
  Motion m;
  m.kind = Motion::Kind::keyframes;
  m.keyframes = {{0.0, {{0, 1, 0}, from_yaw_pitch_roll(0, 0, 0)}},
                 {1.0, {{0.3, 1.2, -0.1}, from_yaw_pitch_roll(40 * deg, 20 * deg, -10 * deg)}},
                 {1.5, {{0.1, 1.1, 0.2}, from_yaw_pitch_roll(-30 * deg, 5 * deg, 15 * deg)}}};
  for (double t : {0.3, 0.7, 1.2, 1.4}) expect_velocity_matches_poses(m, t, 1e-4);
}

Motion idle_motion(uint64_t seed, const char* device) {
  Motion m;
  m.kind = Motion::Kind::idle;
  m.base = {{0.1, 1.2, -0.05}, from_yaw_pitch_roll(30 * deg, -10 * deg, 0)};
  m.idle.sway_m = 0.02;
  m.idle.turn_rad = 10 * deg;
  m.idle.phase_rad = idle_phases(seed, device);
  return m;
}

TEST(Motion, IdleVelocityIsTheDerivativeOfThePose) {
  const Motion m = idle_motion(3, "hmd");
  for (double t = 0.37; t < 60.0; t += 4.1) expect_velocity_matches_poses(m, t, 5e-5);
}

TEST(Motion, IdleStaysNearItsRestingPose) {
  const Motion m = idle_motion(5, "hmd");
  double largest_offset_m = 0.0, largest_turn_rad = 0.0;
  for (double t = 0.0; t < 600.0; t += 0.05) {
    const DevicePose p = evaluate(m, t);
    largest_offset_m = std::max(largest_offset_m, length(position(p) - m.base.position));
    largest_turn_rad = std::max(largest_turn_rad, angle_between(m.base.orientation, orientation(p)));
  }
  // Offsets: (½A, A, ½A) at most, |·| ≤ A·√1.5; turns: yaw ≤ T, pitch ≤ 0.4 T, roll ≤ 0.2 T.
  EXPECT_LE(largest_offset_m, 0.02 * std::sqrt(1.5) + 1e-6);
  EXPECT_LE(largest_turn_rad, 1.6 * 10 * deg + 1e-6);
  // …and it does move, by most of that.
  EXPECT_GE(largest_offset_m, 0.019);
  EXPECT_GE(largest_turn_rad, 7 * deg);
}

TEST(Motion, IdleBreathesAtItsRate) {
  Motion m = idle_motion(9, "chest");
  m.base.orientation = {};  // so that the breath's rise is stage +Y
  m.idle.turn_rad = 0.0;
  // 0.25 Hz: the height repeats every 4 s, and half a breath later it is mirrored about the rest.
  for (double t : {0.3, 1.7, 10.2}) {
    const double y = position(evaluate(m, t)).y, y4 = position(evaluate(m, t + 4.0)).y;
    const double y2 = position(evaluate(m, t + 2.0)).y;
    EXPECT_NEAR(y4, y, 1e-6);
    EXPECT_NEAR(y2 - 1.2, -(y - 1.2), 1e-6);
  }
}

TEST(Motion, IdleIsDeterministicPerSeedAndDevice) {
  const Motion a = idle_motion(1, "hmd"), again = idle_motion(1, "hmd");
  const Motion other_seed = idle_motion(2, "hmd"), other_device = idle_motion(1, "chest");
  double differs_seed = 0.0, differs_device = 0.0;
  for (double t = 0.0; t < 20.0; t += 0.5) {
    EXPECT_EQ(position(evaluate(a, t)).y, position(evaluate(again, t)).y);
    EXPECT_EQ(orientation(evaluate(a, t)).y, orientation(evaluate(again, t)).y);
    differs_seed = std::max(differs_seed, length(position(evaluate(a, t)) - position(evaluate(other_seed, t))));
    differs_device = std::max(differs_device, length(position(evaluate(a, t)) - position(evaluate(other_device, t))));
  }
  EXPECT_GT(differs_seed, 1e-3);
  EXPECT_GT(differs_device, 1e-3);
  // The phases themselves: fixed numbers in [0, 2π).
  for (double p : idle_phases(1, "hmd")) {
    EXPECT_GE(p, 0.0);
    EXPECT_LT(p, 2 * pi);
  }
}

TEST(Motion, StillHasZeroVelocity) {
  Motion m;
  m.base.position = {1, 2, 3};
  const DevicePose p = evaluate(m, 12.0);
  expect_near(position(p), {1, 2, 3}, 1e-6, "position");
  expect_near(linear(p), {0, 0, 0}, 0.0, "linear");
  expect_near(angular(p), {0, 0, 0}, 0.0, "angular");
}

}  // namespace
}  // namespace mesen::simxr::test
