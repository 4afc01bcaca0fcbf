// The per-avatar gaze controller: episodes (§2), partners (§3), the head-eye split (§1) and
// the §4 extras the preset switches on.
#include "mesen/gaze/gaze_controller.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "mesen/gaze/episodes.hpp"
#include "mesen/gaze/head_eye_split.hpp"
#include "mesen/gaze/target_choice.hpp"

namespace mesen::gaze {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
constexpr double kRadPerDeg = std::numbers::pi / 180.0;
constexpr double kMinEpisodeS = 1e-3;  // keeps a degenerate preset (L = 0) from spinning
constexpr double kMaxDtS = 1.0;        // a longer stall is taken as one second
constexpr double kCatchUpS = 30.0;     // further behind than this, the process starts afresh
constexpr double kMinVergenceDistanceM = 0.1;
constexpr double kHeadGoalJumpDeg = 5.0;  // a goal that jumps this far in a frame starts a new move

Angles2 direction_of(const glm::dvec3& v) {
  return {std::atan2(v.x, v.z) * kDegPerRad, std::atan2(v.y, std::hypot(v.x, v.z)) * kDegPerRad};
}

glm::dvec3 unit_from(Angles2 a) {
  const double yaw = a.yaw_deg * kRadPerDeg;
  const double pitch = a.pitch_deg * kRadPerDeg;
  return {std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw)};
}

// head_from_torso for a head at yaw/pitch relative to the torso (pitch positive looks up,
// which is a negative rotation about +X in glTF's frame).
glm::dvec3 head_from_torso(Angles2 head, const glm::dvec3& torso_v) {
  const double cy = std::cos(head.yaw_deg * kRadPerDeg), sy = std::sin(head.yaw_deg * kRadPerDeg);
  const double cp = std::cos(head.pitch_deg * kRadPerDeg), sp = std::sin(head.pitch_deg * kRadPerDeg);
  // Undo yaw (about +Y), then undo pitch.
  const double x = cy * torso_v.x - sy * torso_v.z;
  const double z1 = sy * torso_v.x + cy * torso_v.z;
  const double y = cp * torso_v.y - sp * z1;
  const double z = sp * torso_v.y + cp * z1;
  return {x, y, z};
}

}  // namespace

GazeController::GazeController(GazePreset preset, Personality personality, std::uint64_t seed)
    : preset_(std::move(preset)),
      personality_(personality),
      rng_(seed),
      blinks_(preset_.blink),
      alpha_(std::clamp(personality.alpha, 0.0, 1.0)),
      beta_(std::clamp(personality.beta, 0.0, 1.0)) {}

void GazeController::draw_personality() {
  alpha_ = std::clamp(personality_.sigma_alpha > 0.0
                          ? rng_.normal(personality_.alpha, personality_.sigma_alpha)
                          : personality_.alpha,
                      0.0, 1.0);
  beta_ = std::clamp(personality_.sigma_beta > 0.0
                         ? rng_.normal(personality_.beta, personality_.sigma_beta)
                         : personality_.beta,
                     0.0, 1.0);
}

void GazeController::take_target(const GazeInputs& in, SpeechState state, bool look) {
  const bool keep = target_.kind != TargetKind::Camera &&
                    target_.at_partner() == look &&
                    is_eligible_partner(in.seats, in.self_seat, state, target_.seat);
  if (keep && started_) return;  // §2: a "look" drawn while looking keeps the target
  const int partner = choose_partner(in.seats, in.self_seat, state, last_looked_s_, now_s_, rng_);
  GazeTarget next = look && partner >= 0
                        ? choose_look(partner, preset_, rng_)
                        : choose_averted(partner, preset_, personality_,
                                         in.camera_world_m.has_value(), rng_);
  if (!(next == target_) || !started_) {
    target_ = next;
    target_changed_ = true;
  }
}

void GazeController::redecide_episode(const GazeInputs& in, SpeechState state) {
  // §2 [ours]: the first episode of a state comes from the stationary distribution.
  const StateGaze& gaze = preset_.gaze_for(state);
  const double averted_ms = mean_averted_ms(gaze.share_R, gaze.mean_look_ms);
  looking_ = gaze.share_R >= 1.0 || (gaze.share_R > 0.0 && rng_.chance(gaze.share_R));
  const double remaining_ms =
      draw_residual_ms(looking_ ? gaze.mean_look_ms : averted_ms, preset_.episodes, rng_);
  episode_end_s_ = now_s_ + remaining_ms / 1000.0;
  take_target(in, state, looking_);
}

void GazeController::advance_episodes(const GazeInputs& in, SpeechState state) {
  const StateGaze& gaze = preset_.gaze_for(state);
  const double averted_ms = mean_averted_ms(gaze.share_R, gaze.mean_look_ms);
  while (now_s_ >= episode_end_s_) {
    // The two states alternate; R = 1 never averts and R = 0 never looks.
    bool look = !looking_;
    if (look && gaze.share_R <= 0.0) look = false;
    if (!look && gaze.share_R >= 1.0) look = true;
    const double mean_ms = look ? gaze.mean_look_ms : averted_ms;
    looking_ = look;
    episode_end_s_ +=
        std::max(draw_episode_ms(mean_ms, preset_.episodes, rng_) / 1000.0, kMinEpisodeS);
    take_target(in, state, look);
  }
}

glm::dvec3 GazeController::eyes_from_world(const GazeInputs& in, const glm::dvec3& world_m) const {
  const glm::dvec3 torso_m = glm::conjugate(in.world_from_torso.orientation) *
                             (world_m - in.world_from_torso.position_m);
  return torso_m - in.torso_eyes_m;
}

GazeController::Resolved GazeController::resolve(const GazeInputs& in, const GazeTarget& target) const {
  const int n = static_cast<int>(in.seats.size());
  const bool seat_ok = target.seat >= 0 && target.seat < n;
  if (target.kind == TargetKind::Camera && in.camera_world_m) {
    const glm::dvec3 v = eyes_from_world(in, *in.camera_world_m);
    return {v, direction_of(v)};
  }
  if (seat_ok && target.kind == TargetKind::Face) {
    const glm::dvec3 v = eyes_from_world(in, in.seats[target.seat].face_world_m);
    return {v, direction_of(v)};
  }
  if (seat_ok && target.kind == TargetKind::UpperBody) {
    const glm::dvec3 v = eyes_from_world(in, in.seats[target.seat].chest_world_m);
    return {v, direction_of(v)};
  }
  // Averted (or a partner who left): offset from the partner's face, or from straight ahead.
  glm::dvec3 base{0.0, 0.0, 2.0};
  if (seat_ok) base = eyes_from_world(in, in.seats[target.seat].face_world_m);
  Angles2 direction = direction_of(base) + Angles2{target.avert_yaw_deg, target.avert_pitch_deg};
  direction.yaw_deg = wrap_deg(direction.yaw_deg);
  direction.pitch_deg = std::clamp(direction.pitch_deg, -89.0, 89.0);
  return {unit_from(direction) * glm::length(base), direction};
}

void GazeController::add_vergence(const Resolved& target, GazeOutput& out) const {
  // §4 vergence: each eye aims at the point itself. The head pivot is taken at the eyes'
  // midpoint, close enough for the few tenths of a degree this changes.
  const glm::dvec3 in_head = head_from_torso(head_, target.in_eyes_m);
  if (glm::length(in_head) < kMinVergenceDistanceM) return;  // no point to converge on
  const Angles2 cyclopean = direction_of(in_head);
  const glm::dvec3 half_ipd{preset_.interpupillary_m / 2.0, 0.0, 0.0};  // left eye at +X
  const Angles2 left = wrapped_difference(direction_of(in_head - half_ipd), cyclopean);
  const Angles2 right = wrapped_difference(direction_of(in_head + half_ipd), cyclopean);
  const Angles2 left_eye = clamp_to_eye_range(Angles2{out.left_eye.yaw_deg, out.left_eye.pitch_deg} + left, preset_.dyn);
  const Angles2 right_eye = clamp_to_eye_range(Angles2{out.right_eye.yaw_deg, out.right_eye.pitch_deg} + right, preset_.dyn);
  out.left_eye = {left_eye.yaw_deg, left_eye.pitch_deg};
  out.right_eye = {right_eye.yaw_deg, right_eye.pitch_deg};
}

GazeOutput GazeController::update(double dt_s, const GazeInputs& in) {
  // Time only moves forward, by a sane step (NaN, negative or a stall of minutes are not steps).
  if (!(dt_s > 0.0)) dt_s = 0.0;
  now_s_ += std::min(dt_s, kMaxDtS);
  const int n = static_cast<int>(in.seats.size());
  if (static_cast<int>(last_looked_s_.size()) != n) last_looked_s_.assign(n, -1e9);
  const SpeechState state =
      in.self_seat >= 0 && in.self_seat < n ? in.seats[in.self_seat].state : SpeechState::Idle;

  target_changed_ = false;
  if (!started_ || state != state_) {
    state_ = state;
    redecide_episode(in, state);
    started_ = true;
  }
  // Nobody watched the process for a long while (a stall): a fresh stationary draw is its
  // exact law, and cheaper than replaying every episode missed.
  if (now_s_ - episode_end_s_ > kCatchUpS) redecide_episode(in, state);
  advance_episodes(in, state);
  // §3: the floor moved without this seat's state changing (another person took the turn);
  // the episode goes on, at the right person. With two seats the partner never goes stale.
  const bool camera_gone = target_.kind == TargetKind::Camera && !in.camera_world_m;
  const bool partner_stale = target_.kind != TargetKind::Camera && target_.seat >= 0 &&
                             !is_eligible_partner(in.seats, in.self_seat, state, target_.seat);
  if (camera_gone || partner_stale) take_target(in, state, looking_);
  if (target_changed_) draw_personality();
  if (target_.at_partner() && target_.seat >= 0 && target_.seat < n)
    last_looked_s_[target_.seat] = now_s_;

  const Resolved aim = resolve(in, target_);
  const HeadEyeSplit split = split_gaze(aim.direction.yaw_deg, aim.direction.pitch_deg, alpha_, beta_);
  const Angles2 head_goal{split.head_yaw_deg, split.head_pitch_deg};
  const Angles2 eye_goal{split.eye_yaw_deg, split.eye_pitch_deg};
  const Angles2 gaze_goal = head_goal + eye_goal;

  GazeOutput out;
  out.target = target_;
  out.target_yaw_deg = aim.direction.yaw_deg;
  out.target_pitch_deg = aim.direction.pitch_deg;
  if (target_changed_) {
    out.shift_started = true;
    out.shift_amplitude_deg = magnitude_deg(wrapped_difference(gaze_goal, head_ + eye_));
  }

  if (!preset_.dynamics) {
    head_ = head_goal;
    eye_ = eye_goal;
  } else {
    const Dynamics& dyn = preset_.dyn;
    if (target_changed_) {
      const Angles2 gaze_now = head_ + eye_;
      gaze_move_ = {gaze_now, now_s_,
                    saccade_duration_ms(magnitude_deg(wrapped_difference(gaze_goal, gaze_now)), dyn) / 1000.0,
                    Profile::HalfCosine};
      eye_move_ = {eye_, now_s_, gaze_move_.duration_s, Profile::HalfCosine};
      head_move_ = {head_, now_s_ + dyn.head_latency_ms / 1000.0,
                    head_duration_ms(magnitude_deg(wrapped_difference(head_goal, head_)), dyn) / 1000.0};
    } else if (head_move_.done(now_s_) &&
               magnitude_deg(wrapped_difference(head_goal, last_head_goal_)) > kHeadGoalJumpDeg) {
      // The goal jumped without a new target (the split's step at 130°, the torso turning):
      // move there smoothly instead of snapping.
      head_move_ = {head_, now_s_, head_duration_ms(magnitude_deg(wrapped_difference(head_goal, head_)), dyn) / 1000.0};
    }
    last_head_goal_ = head_goal;
    head_ = head_move_.at(now_s_, head_goal);
    // With VOR the eyes hold the gaze direction against the moving head; without it they
    // make their own move relative to the head and the gaze drifts while the head turns.
    const Angles2 eye = dyn.vor ? wrapped_difference(gaze_move_.at(now_s_, gaze_goal), head_)
                                : eye_move_.at(now_s_, eye_goal);
    eye_ = clamp_to_eye_range(eye, dyn);
  }

  out.head_yaw_deg = head_.yaw_deg;
  out.head_pitch_deg = head_.pitch_deg;
  out.left_eye = {eye_.yaw_deg, eye_.pitch_deg};
  out.right_eye = out.left_eye;
  if (preset_.measured_eyes && in.measured_eyes) {
    out.left_eye = *in.measured_eyes;
    out.right_eye = *in.measured_eyes;
  } else if (preset_.vergence) {
    add_vergence(aim, out);
  }

  if (preset_.blinks) {
    const Blinks& law = preset_.blink;
    const double rate = state == SpeechState::Idle ? law.rest_per_min : law.conversation_per_min;
    out.blink_started = blinks_.update(now_s_, rate, out.shift_amplitude_deg, rng_);
    const double blink = blinks_.closure(now_s_);
    const double eye_pitch = 0.5 * (out.left_eye.pitch_deg + out.right_eye.pitch_deg);
    const double down_range_deg = std::max(preset_.dyn.eye_pitch_down_limit_deg, 1.0);
    const double droop = law.lid_follows_pitch * std::clamp(-eye_pitch / down_range_deg, 0.0, 1.0);
    out.eyelid_closure = blink + (1.0 - blink) * droop;
  }
  return out;
}

}  // namespace mesen::gaze
