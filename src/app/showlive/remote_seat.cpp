#include "showlive/remote_seat.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include <glm/gtc/quaternion.hpp>

#include "mesen/show/face_from_show.hpp"
#include "showlive/blend.hpp"

namespace mesen::app {

net::SeatState blend_states(const net::SeatState& a, const net::SeatState& b, double u) {
  const double clamped = std::clamp(u, 0.0, 1.0);
  net::SeatState s = b;
  s.head = blend_optional(a.head, b.head, clamped, slerp_short);
  s.chest = blend_optional(a.chest, b.chest, clamped, slerp_short);
  s.left_grip = blend_optional(a.left_grip, b.left_grip, u, blend_pose);
  s.right_grip = blend_optional(a.right_grip, b.right_grip, u, blend_pose);
  const auto mix = [&](double x, double y) { return x + (y - x) * clamped; };
  for (size_t i = 0; i < s.curls.size(); ++i) s.curls[i] = mix(a.curls[i], b.curls[i]);
  s.head_yaw_deg = mix(a.head_yaw_deg, b.head_yaw_deg);
  s.head_pitch_deg = mix(a.head_pitch_deg, b.head_pitch_deg);
  s.eye_yaw_deg = mix(a.eye_yaw_deg, b.eye_yaw_deg);
  s.eye_pitch_deg = mix(a.eye_pitch_deg, b.eye_pitch_deg);
  s.eyelids = mix(a.eyelids, b.eyelids);
  for (size_t i = 0; i < s.visemes.size(); ++i) s.visemes[i] = mix(a.visemes[i], b.visemes[i]);
  return s;
}

gaze::GazeOutput gaze_of(const net::SeatState& s) {
  gaze::GazeOutput g;
  g.head_yaw_deg = s.head_yaw_deg;
  g.head_pitch_deg = s.head_pitch_deg;
  g.left_eye = g.right_eye = {s.eye_yaw_deg, s.eye_pitch_deg};
  g.eyelid_closure = s.eyelids;
  // The target from the eyes: the head's turn and the eyes' on it (the paper's split adds up).
  g.target_yaw_deg = s.head_yaw_deg + s.eye_yaw_deg;
  g.target_pitch_deg = s.head_pitch_deg + s.eye_pitch_deg;
  return g;
}

void without_body(net::SeatState& state) {
  state.head.reset();
  state.chest.reset();
  state.left_grip.reset();
  state.right_grip.reset();
}

RemoteSeat::RemoteSeat(const avatar::AvatarModel& avatar, const glm::mat4& world_from_seat_hips)
    : avatar_(&avatar), world_from_seat_hips_(world_from_seat_hips) {}

void RemoteSeat::take_face(const net::SeatState& state) {
  gaze_ = gaze_of(state);
  for (size_t v = 0; v < visemes_.size(); ++v) visemes_[v] = float(state.visemes[v]);
  has_face_ = true;
}

void RemoteSeat::set_head_mode(show::HeadMode mode, double blend_weight) {
  head_mode_ = mode;
  blend_weight_ = blend_weight;
  if (body_) body_->set_head_mode(mode, blend_weight);
}

void RemoteSeat::pose(const net::SeatState& state, double time_s, avatar::AvatarPose& pose) {
  take_face(state);
  if (!body_ || std::abs(body_scale_ - state.avatar_scale) > 0.005) {
    show::BodySetup setup;
    setup.world_from_seat_hips = world_from_seat_hips_;
    setup.avatar_scale = state.avatar_scale;
    setup.head_mode = head_mode_;
    setup.blend_weight = blend_weight_;
    body_.emplace(*avatar_, setup);
    body_scale_ = state.avatar_scale;
  }
  show::TrackingSample world;
  world.time_s = time_s;
  if (state.head) world.head = gaze::Pose{{0.0, 0.0, 0.0}, *state.head};
  if (state.chest) world.chest = gaze::Pose{{0.0, 0.0, 0.0}, *state.chest};
  world.left_grip = state.left_grip;
  world.right_grip = state.right_grip;
  world.left = {state.curls[0], state.curls[1]};
  world.right = {state.curls[2], state.curls[3]};
  pose.bone_rotations = {};
  pose.expression_weights.clear();
  pose.look.reset();
  body_->solve_world(world, &gaze_, pose);
  show::apply_visemes(visemes_, *avatar_, pose);
}

}  // namespace mesen::app
