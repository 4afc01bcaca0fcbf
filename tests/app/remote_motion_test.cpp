// Another seat's head as a participant plays it, through a bad network (issue 13: 10% loss and
// 50 ms of jitter): the studio's states at 90 Hz, a head turning and nodding briskly, through the
// impairment, into the jitter buffer with the participant's own blend (participant/remote_seat),
// played at 90 Hz. All on one virtual clock: no sockets, no sleeping.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include <glm/gtc/quaternion.hpp>

#include "mesen/avatar/load.hpp"
#include "mesen/net/impairment.hpp"
#include "mesen/net/jitter_buffer.hpp"
#include "showlive/remote_seat.hpp"
#include "showlive/tracking_playout.hpp"

namespace mesen::app {
namespace {

constexpr double kRateHz = 90.0;

// Up to 40° of yaw at 0.5 Hz (126°/s at its fastest) and 15° of nodding at 1.5 Hz.
glm::dquat head_at(double t_s) {
  const double yaw = glm::radians(40.0 * std::sin(2.0 * std::numbers::pi * 0.5 * t_s));
  const double pitch = glm::radians(15.0 * std::sin(2.0 * std::numbers::pi * 1.5 * t_s));
  return glm::angleAxis(yaw, glm::dvec3(0, 1, 0)) * glm::angleAxis(pitch, glm::dvec3(1, 0, 0));
}

// The angle between two rotations, 0…180° (q and −q are the same rotation).
double angle_deg(const glm::dquat& a, const glm::dquat& b) {
  const double deg = glm::degrees(glm::angle(a * glm::inverse(b)));
  return deg > 180.0 ? 360.0 - deg : deg;
}

struct Played {
  double largest_step_deg = 0.0;
  double largest_clean_step_deg = 0.0;  // the motion's own, frame to frame
  double mean_error_deg = 0.0;          // against the true head at the play time
  int held = 0, frames = 0;
};

Played play(const net::ImpairmentSpec& spec, double seconds) {
  net::Impairment network(spec);
  net::JitterBuffer<net::SeatState> buffer(blend_states);
  Played p;
  std::optional<glm::dquat> last;
  double error_sum = 0.0;
  uint32_t peer = 0;
  std::vector<uint8_t> bytes;
  std::vector<net::SeatState> sent;
  const auto frames = int(seconds * kRateHz);
  for (int k = 0; k < frames; ++k) {
    const double t_s = k / kRateHz;
    const auto t_us = int64_t(std::llround(t_s * 1e6));
    // The studio's state for this tick goes out (its index is the packet); what is due arrives.
    net::SeatState s;
    s.time_ticks = uint32_t(std::llround(t_s * 1e4));
    s.head = head_at(t_s);
    sent.push_back(s);
    network.arrive(0, std::vector<uint8_t>{uint8_t(k), uint8_t(k >> 8), uint8_t(k >> 16)}, t_us);
    while (network.take_due(t_us, peer, bytes)) {
      const net::SeatState& got = sent[size_t(bytes[0]) | size_t(bytes[1]) << 8 | size_t(bytes[2]) << 16];
      buffer.push(double(got.time_ticks) * 1e-4, t_s, got);
    }
    net::SeatState shown;
    const net::Playout how = buffer.sample(t_s, shown);
    if (how == net::Playout::empty || !shown.head) continue;
    p.held += how == net::Playout::held ? 1 : 0;
    if (last) p.largest_step_deg = std::max(p.largest_step_deg, angle_deg(*shown.head, *last));
    if (k > 0) p.largest_clean_step_deg = std::max(p.largest_clean_step_deg, angle_deg(head_at(t_s), head_at(t_s - 1.0 / kRateHz)));
    error_sum += angle_deg(*shown.head, head_at(t_s - buffer.delay_s()));
    ++p.frames;
    last = shown.head;
  }
  p.mean_error_deg = error_sum / std::max(1, p.frames);
  return p;
}

TEST(RemoteMotion, TenPercentLossAndFiftyMillisecondsOfJitterNeverSnapTheHead) {
  net::ImpairmentSpec spec;
  spec.loss = 0.1;
  spec.jitter_ms = 50.0;
  for (const uint64_t seed : {1u, 2u, 3u}) {
    spec.seed = seed;
    const Played p = play(spec, 60.0);
    std::printf("seed %llu: largest step %.2f° a frame (the motion's own %.2f°), mean error %.2f°, %d of %d frames held\n",
                static_cast<unsigned long long>(seed), p.largest_step_deg, p.largest_clean_step_deg, p.mean_error_deg, p.held,
                p.frames);
    EXPECT_GT(p.frames, 5300);
    EXPECT_LE(p.largest_step_deg, 10.0) << "seed " << seed;
    EXPECT_LT(p.mean_error_deg, 3.0) << "seed " << seed;  // it plays the head as it was, a delay behind
  }
}

TEST(RemoteMotion, WithoutImpairmentThePlayedHeadIsTheSentOne) {
  const Played p = play(net::ImpairmentSpec{}, 10.0);
  EXPECT_EQ(p.held, 0);
  EXPECT_LE(p.largest_step_deg, p.largest_clean_step_deg + 0.01);
  EXPECT_LT(p.mean_error_deg, 0.05);
}

// A seat whose states come without a body (its performer gone: the studio sends none; or the
// studio gone: the participant's buffer holds, and gives none): held where it was, then eased to
// sitting, as the body solver does with lost devices.
TEST(RemoteMotion, ASeatWhoseBodyIsGoneIsHeldThenEasedToItsSeat) {
  const avatar::AvatarModel host = avatar::load_avatar(std::string(MESEN_ASSET_DIR) + "/avatars/host.vrm");
  const glm::mat4 seat(1.0f);
  RemoteSeat waving(host, seat), resting(host, seat);
  net::SeatState raised;
  raised.head = glm::dquat(1, 0, 0, 0);
  raised.right_grip = gaze::Pose{{0.3, 1.3, -0.35}, glm::dquat(1, 0, 0, 0)};
  net::SeatState lost = raised;
  without_body(lost);
  avatar::AvatarPose pose, rest;
  const auto upper_arm = [](const avatar::AvatarPose& p) {
    return glm::dquat(p.bone_rotations[size_t(avatar::HumanoidBone::rightUpperArm)].value_or(glm::quat(1, 0, 0, 0)));
  };
  resting.pose(lost, 0.0, rest);  // never tracked: the seated rest
  std::optional<glm::dquat> raised_arm, before_last;
  for (int k = 0; k <= int(5.0 * kRateHz); ++k) {
    const double t = k / kRateHz;
    before_last = upper_arm(pose);
    waving.pose(t < 1.0 ? raised : lost, t, pose);
    if (k == int(1.0 * kRateHz) - 1) raised_arm = upper_arm(pose);
    if (k == int(1.5 * kRateHz)) {
      EXPECT_LT(angle_deg(upper_arm(pose), *raised_arm), 1.0) << "held at 1.5 s";
    }
  }
  ASSERT_TRUE(raised_arm);
  // By 5 s the hand has come down to the lap (its fallback, reached by the arm's IK, so not the
  // exact angles of a seat never tracked) and rests there.
  EXPECT_GT(angle_deg(upper_arm(pose), *raised_arm), 30.0) << "eased down by 5 s";
  EXPECT_LT(angle_deg(upper_arm(pose), upper_arm(rest)), 0.5 * angle_deg(*raised_arm, upper_arm(rest)));
  EXPECT_LT(angle_deg(upper_arm(pose), *before_last), 0.05) << "and still";
}

// The studio's side (issue 13): a participant's tracking through 10% loss and 0–50 ms of jitter,
// played through the studio's TrackingPlayout at 90 Hz, against the newest message as it comes.
TEST(RemoteMotion, TheStudioPlaysTrackingThroughItsJitterBuffer) {
  net::ImpairmentSpec spec;
  spec.loss = 0.1;
  spec.jitter_ms = 50.0;
  spec.seed = 4;
  net::Impairment network(spec);
  TrackingPlayout playout;
  std::vector<net::Tracking> sent;
  std::optional<net::Tracking> newest;
  std::optional<glm::dquat> last_played, last_newest;
  double largest_played_deg = 0.0, largest_newest_deg = 0.0, error_sum = 0.0;
  int frames = 0;
  uint32_t peer = 0;
  std::vector<uint8_t> bytes;
  for (int k = 0; k < int(60.0 * kRateHz); ++k) {
    const double t_s = k / kRateHz;
    const auto t_us = int64_t(std::llround(t_s * 1e6));
    net::Tracking t;
    t.time_ticks = uint32_t(std::llround(t_s * 1e4));
    t.head = gaze::Pose{{0.0, 1.2, 0.0}, head_at(t_s)};
    sent.push_back(t);
    network.arrive(0, std::vector<uint8_t>{uint8_t(k), uint8_t(k >> 8), uint8_t(k >> 16)}, t_us);
    while (network.take_due(t_us, peer, bytes)) {
      const net::Tracking& got = sent[size_t(bytes[0]) | size_t(bytes[1]) << 8 | size_t(bytes[2]) << 16];
      if (!newest || got.time_ticks > newest->time_ticks) newest = got;  // the studio's session keeps the newest
      playout.offer(*newest, t_s);
    }
    const std::optional<net::Tracking> played = playout.at(t_s);
    if (!played || !newest) continue;
    if (last_played) largest_played_deg = std::max(largest_played_deg, angle_deg(played->head->orientation, *last_played));
    if (last_newest) largest_newest_deg = std::max(largest_newest_deg, angle_deg(newest->head->orientation, *last_newest));
    error_sum += angle_deg(played->head->orientation, head_at(t_s - playout.delay_s()));
    last_played = played->head->orientation;
    last_newest = newest->head->orientation;
    ++frames;
  }
  std::printf("the studio's playout: largest step %.2f° a frame (the newest as it comes: %.2f°), mean error %.2f°, "
              "%llu of %d ticks held, delay %.0f ms\n",
              largest_played_deg, largest_newest_deg, error_sum / frames, static_cast<unsigned long long>(playout.held()),
              frames, 1e3 * playout.delay_s());
  EXPECT_LE(largest_played_deg, 10.0);
  EXPECT_LT(largest_played_deg, largest_newest_deg);
  EXPECT_LT(error_sum / frames, 3.0);
}

TEST(RemoteMotion, TrackingBlendsHalfwayAndCarriesGripsOn) {
  net::Tracking a, b;
  a.time_ticks = 100;
  b.time_ticks = 200;
  a.head = gaze::Pose{{0.0, 1.0, 0.0}, glm::dquat(1, 0, 0, 0)};
  b.head = gaze::Pose{{0.2, 1.0, 0.0}, glm::angleAxis(glm::radians(40.0), glm::dvec3(0, 1, 0))};
  a.right_grip = gaze::Pose{{0.3, 0.8, -0.3}, glm::dquat(1, 0, 0, 0)};
  b.right_grip = gaze::Pose{{0.3, 1.0, -0.3}, glm::dquat(1, 0, 0, 0)};
  a.trigger = {0.0, 1.0};
  b.trigger = {1.0, 1.0};
  const net::Tracking half = blend_tracking(a, b, 0.5);
  EXPECT_NEAR(half.head->position_m.x, 0.1, 1e-9);
  EXPECT_NEAR(angle_deg(half.head->orientation, glm::dquat(1, 0, 0, 0)), 20.0, 1e-6);
  EXPECT_NEAR(half.trigger[0], 0.5, 1e-9);
  const net::Tracking beyond = blend_tracking(a, b, 1.5);  // extrapolated: positions carried on
  EXPECT_NEAR(beyond.right_grip->position_m.y, 1.1, 1e-9);
  EXPECT_NEAR(angle_deg(beyond.head->orientation, b.head->orientation), 0.0, 1e-6);
}

// The show's head mode for another seat (ShowConfig): hmd turns its head with the headset, model
// takes the gaze model's head, here looking straight ahead; switched live, the next pose follows.
TEST(RemoteMotion, TheShowsHeadModeDecidesWhoseHeadIsDrawn) {
  const avatar::AvatarModel host = avatar::load_avatar(std::string(MESEN_ASSET_DIR) + "/avatars/host.vrm");
  const glm::mat4 seat(1.0f);
  net::SeatState state;
  // World rotations of a headset and a chest that look down their −Z (OpenXR's), the seat facing
  // +Z: the chest square to the seat, the headset turned 30° to the left of it.
  state.head = glm::angleAxis(glm::radians(180.0 + 30.0), glm::dvec3(0, 1, 0));
  state.chest = glm::angleAxis(glm::radians(180.0), glm::dvec3(0, 1, 0));
  state.head_yaw_deg = 0.0;  // the model: straight ahead
  const auto head_turn = [](const avatar::AvatarPose& p) {
    const auto bone = [&](avatar::HumanoidBone b) {
      return glm::dquat(p.bone_rotations[size_t(b)].value_or(glm::quat(1, 0, 0, 0)));
    };
    return bone(avatar::HumanoidBone::neck) * bone(avatar::HumanoidBone::head);
  };
  RemoteSeat hmd(host, seat), model(host, seat), switched(host, seat);
  model.set_head_mode(show::HeadMode::model, 0.5);
  avatar::AvatarPose with_hmd, with_model, after_switch;
  hmd.pose(state, 0.0, with_hmd);
  model.pose(state, 0.0, with_model);
  switched.pose(state, 0.0, after_switch);
  switched.set_head_mode(show::HeadMode::model, 0.5);
  switched.pose(state, 1.0 / kRateHz, after_switch);
  const double between_deg = angle_deg(head_turn(with_hmd), head_turn(with_model));
  std::printf("the head with hmd and with model: %.1f degrees apart\n", between_deg);
  EXPECT_GT(between_deg, 20.0);
  EXPECT_LT(angle_deg(head_turn(with_model), glm::dquat(1, 0, 0, 0)), 5.0);
  EXPECT_LT(angle_deg(head_turn(after_switch), head_turn(with_model)), 1.0);
}

}  // namespace
}  // namespace mesen::app
