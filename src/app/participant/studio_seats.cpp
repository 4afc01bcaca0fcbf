#include "participant/studio_seats.hpp"

#include <cmath>
#include <utility>

#include <fmt/format.h>
#include <glm/gtc/quaternion.hpp>

#include "mesen/show/face_from_show.hpp"

namespace mesen::app {
namespace {

constexpr int64_t kPingEveryUs = 500'000;
constexpr int64_t kRetryEveryUs = 2'000'000;

glm::dquat slerp_short(const glm::dquat& a, glm::dquat b, double u) {
  if (glm::dot(a, b) < 0.0) b = -b;
  return glm::normalize(glm::slerp(a, b, u));
}

template <typename T>
std::optional<T> blend_optional(const std::optional<T>& a, const std::optional<T>& b, double u,
                                const std::function<T(const T&, const T&, double)>& f) {
  if (a && b) return f(*a, *b, u);
  return u < 0.5 ? a : b;
}

// Between two states of a seat: rotations along the shorter arc, the rest straight; past the
// second (u > 1) carried on the same way for the short extrapolation.
net::SeatState blend_states(const net::SeatState& a, const net::SeatState& b, double u) {
  const double clamped = std::clamp(u, 0.0, 1.0);
  net::SeatState s = b;
  const std::function<glm::dquat(const glm::dquat&, const glm::dquat&, double)> rot = slerp_short;
  const std::function<gaze::Pose(const gaze::Pose&, const gaze::Pose&, double)> pose = [](const gaze::Pose& p,
                                                                                         const gaze::Pose& q, double t) {
    return gaze::Pose{p.position_m + (q.position_m - p.position_m) * t, slerp_short(p.orientation, q.orientation, std::clamp(t, 0.0, 1.0))};
  };
  s.head = blend_optional(a.head, b.head, clamped, rot);
  s.chest = blend_optional(a.chest, b.chest, clamped, rot);
  s.left_grip = blend_optional(a.left_grip, b.left_grip, u, pose);
  s.right_grip = blend_optional(a.right_grip, b.right_grip, u, pose);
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

}  // namespace

StudioSeats::StudioSeats(StudioLink link, const std::vector<avatar::AvatarModel>& avatars,
                         const std::array<glm::mat4, 2>& seats, std::function<int64_t()> now_us)
    : link_(std::move(link)),
      avatars_(avatars),
      seats_(seats),
      now_us_(std::move(now_us)),
      session_(link_.show, link_.performer, link_.seat_wanted, net::SharedSecret::from_passphrase(link_.secret)) {
  for (size_t k = 0; k < avatars_.size(); ++k) remotes_.push_back({net::JitterBuffer<net::SeatState>(blend_states), {}, {}, 0.0, {}, {}, false, 0});
  connect();
}

void StudioSeats::connect() {
  transport_ = net::Transport::connect(link_.host, link_.port);
  connected_ = false;
  retry_at_us_ = now_us_() + kRetryEveryUs;
}

void StudioSeats::flush(std::vector<net::Outgoing>& out) {
  for (const net::Outgoing& o : out) transport_->send(o);
  transport_->flush();
  out.clear();
}

void StudioSeats::pump() {
  std::vector<net::Outgoing> out;
  net::Transport::Event e;
  while (transport_->poll(e, 0)) {
    switch (e.kind) {
      case net::Transport::Event::Kind::connected:
        connected_ = true;
        session_.start(out);
        break;
      case net::Transport::Event::Kind::received: {
        session_.receive(e.packet, now_us_(), out);
        if (e.packet.size() > 1 && e.packet[1] == uint8_t(net::MessageType::seat_state) && joined()) {
          // The seat whose state this was: the one whose newest state is newer than the buffer's.
          for (size_t k = 0; k < remotes_.size(); ++k) {
            const auto& s = session_.seat_state(int(k));
            Remote& r = remotes_[k];
            if (!s || s->time_ticks <= r.last_ticks) continue;
            r.last_ticks = s->time_ticks;
            r.buffer.push(double(s->time_ticks) * 1e-4, double(studio_now_us()) * 1e-6, *s);
          }
        }
        break;
      }
      case net::Transport::Event::Kind::disconnected:
        connected_ = false;
        news_ += "studio: lost the connection; the others are held where they were, connecting again every 2 s\n";
        retry_at_us_ = now_us_() + kRetryEveryUs;
        break;
      case net::Transport::Event::Kind::none: break;
    }
  }
  flush(out);
  if (!connected_ && now_us_() >= retry_at_us_) connect();
  if (joined() && now_us_() - last_ping_us_ >= kPingEveryUs) {
    last_ping_us_ = now_us_();
    session_.ping(last_ping_us_, out);
    flush(out);
  }
  if (session_.state() != reported_) {
    reported_ = session_.state();
    if (reported_ == net::ParticipantSession::State::joined)
      news_ += fmt::format("studio: joined show '{}' at {}:{} in seat {}\n", link_.show, link_.host, link_.port,
                           char('a' + session_.seat()));
    else if (reported_ == net::ParticipantSession::State::refused)
      news_ += fmt::format("studio: refused ({})\n", net::refused_reason_name(session_.refused_because().value_or(net::RefusedReason::wrong_secret)));
  }
}

void StudioSeats::advance(double time_s) {
  show_time_s_ = time_s;
  pump();
}

const gaze::GazeOutput* StudioSeats::gaze(int seat) const {
  const Remote& r = remotes_[size_t(seat)];
  return r.has_face ? &r.gaze : nullptr;
}

const std::array<float, speech::kVisemeCount>* StudioSeats::visemes(int seat) const {
  const Remote& r = remotes_[size_t(seat)];
  return r.has_face ? &r.visemes : nullptr;
}

void StudioSeats::pose(double time_s, int own_seat, std::vector<avatar::AvatarPose*>& poses) {
  const double now_s = double(studio_now_us()) * 1e-6;
  for (size_t k = 0; k < remotes_.size() && k < poses.size(); ++k) {
    Remote& r = remotes_[k];
    net::SeatState state;
    if (int(k) == own_seat) {
      // The performer's own face: the newest the studio sent (its body is the performer's own).
      if (const auto& newest = session_.seat_state(int(k))) {
        r.gaze = gaze_of(*newest);
        for (size_t v = 0; v < r.visemes.size(); ++v) r.visemes[v] = float(newest->visemes[v]);
        r.has_face = true;
      }
      continue;
    }
    if (r.buffer.sample(now_s, state) == net::Playout::empty) continue;
    r.gaze = gaze_of(state);
    for (size_t v = 0; v < r.visemes.size(); ++v) r.visemes[v] = float(state.visemes[v]);
    r.has_face = true;
    if (!r.body || std::abs(r.body_scale - state.avatar_scale) > 0.005) {
      show::BodySetup setup;
      setup.world_from_seat_hips = seats_[k];
      setup.avatar_scale = state.avatar_scale;
      r.body.emplace(avatars_[k], setup);
      r.body_scale = state.avatar_scale;
    }
    show::TrackingSample world;
    world.time_s = time_s;
    if (state.head) world.head = gaze::Pose{{0.0, 0.0, 0.0}, *state.head};
    if (state.chest) world.chest = gaze::Pose{{0.0, 0.0, 0.0}, *state.chest};
    world.left_grip = state.left_grip;
    world.right_grip = state.right_grip;
    world.left = {state.curls[0], state.curls[1]};
    world.right = {state.curls[2], state.curls[3]};
    avatar::AvatarPose& pose = *poses[k];
    pose.bone_rotations = {};
    pose.expression_weights.clear();
    pose.look.reset();
    r.body->solve_world(world, &r.gaze, pose);
    show::apply_visemes(r.visemes, avatars_[k], pose);
  }
}

void StudioSeats::send_own(const show::TrackingSample& w, double avatar_scale) {
  if (!joined()) return;
  net::Tracking t;
  t.time_ticks = uint32_t(std::max<int64_t>(0, studio_now_us() / 100));
  t.head = w.head;
  if (w.chest) t.chest = w.chest->orientation;
  t.left_grip = w.left_grip;
  t.right_grip = w.right_grip;
  t.avatar_scale = avatar_scale;
  t.trigger = {w.left.trigger, w.right.trigger};
  t.squeeze = {w.left.squeeze, w.right.squeeze};
  std::vector<net::Outgoing> out;
  session_.send(t, net::Channel::unreliable, out);
  flush(out);
}

std::string StudioSeats::take_news() { return std::exchange(news_, {}); }

}  // namespace mesen::app
