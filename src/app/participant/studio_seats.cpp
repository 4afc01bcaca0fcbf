#include "participant/studio_seats.hpp"

#include "showlive/model_identity.hpp"

#include <cmath>
#include <utility>

#include <fmt/format.h>
#include <glm/gtc/quaternion.hpp>

namespace mesen::app {
namespace {

constexpr int64_t kPingEveryUs = 500'000;
// How often the clock sync's estimate is said while joined (live, not only at the end).
constexpr int64_t kClockReportEveryUs = 10'000'000;
constexpr int64_t kRetryEveryUs = 2'000'000;
// How long a ping waits for its pong before the frame goes on (it then comes a frame later).
constexpr int64_t kPongWaitUs = 3'000;

// Virtual clock: how long a frame waits for the studio's answer before it goes on without.
constexpr int64_t kLockstepWaitUs = 2'000'000;

}  // namespace

StudioSeats::StudioSeats(StudioLink link, const std::vector<avatar::AvatarModel>& avatars,
                         const std::vector<glm::mat4>& seats, std::function<int64_t()> now_us)
    : link_(std::move(link)),
      avatars_(avatars),
      seats_(seats),
      now_us_(std::move(now_us)),
      session_(link_.show, link_.performer, link_.seat_wanted, net::SharedSecret::from_passphrase(link_.secret)) {
  for (size_t k = 0; k < avatars_.size(); ++k)
    remotes_.push_back({net::JitterBuffer<net::SeatState>(blend_states), RemoteSeat(avatars_[k], seats_[k]), {}, 0});
  last_heads_.resize(avatars_.size());
  connect();
}

bool StudioSeats::join_before_start(double timeout_s) {
  const int64_t until_us = now_us_() + int64_t(timeout_s * 1e6);
  while (!joined() && !refused() && now_us_() < until_us) pump(10);
  if (joined()) return true;
  if (!refused())
    news_ += fmt::format("studio: no answer from {}:{} in {:.0f} s\n", link_.host, link_.port, timeout_s);
  return false;
}

bool StudioSeats::answered(uint32_t ticks) const {
  for (size_t k = 0; k < remotes_.size(); ++k) {
    if (int(k) == seat()) continue;
    const auto& last = remotes_[k].last_ticks;
    if (!last || *last + 1 < ticks) return false;  // 1 tick (100 µs) for the two clocks' rounding
  }
  return true;
}

void StudioSeats::connect() {
  if (transport_) {
    earlier_packets_sent_ += transport_->packets_sent();
    if (const net::Impairment* bad = transport_->impairment()) {
      earlier_dropped_ += bad->dropped();
      earlier_duplicated_ += bad->duplicated();
    }
  }
  transport_ = net::Transport::connect(link_.host, link_.port);
  if (link_.impairment) transport_->impair(*link_.impairment, now_us_);
  connected_ = false;
  retry_at_us_ = now_us_() + kRetryEveryUs;
}

void StudioSeats::flush(std::vector<net::Outgoing>& out) {
  for (const net::Outgoing& o : out) transport_->send(o);
  transport_->flush();
  out.clear();
}

void StudioSeats::pump(uint32_t wait_ms) {
  std::vector<net::Outgoing> out;
  pump_events(wait_ms, out);
  flush(out);
  pump_rest(out);
}

void StudioSeats::pump_events(uint32_t wait_ms, std::vector<net::Outgoing>& out) {
  net::Transport::Event e;
  while (transport_->poll(e, std::exchange(wait_ms, 0))) {
    switch (e.kind) {
      case net::Transport::Event::Kind::connected:
        connected_ = true;
        session_.start(out);
        break;
      case net::Transport::Event::Kind::received: {
        session_.receive(e.packet, now_us_(), out);
        if (e.packet.size() > 1 && e.packet[1] == uint8_t(net::MessageType::clock_pong)) ++pongs_;
        if (e.packet.size() > 1 && e.packet[1] == uint8_t(net::MessageType::seat_state) && joined()) {
          // The seat whose state this was: the one whose newest state is newer than the buffer's.
          for (size_t k = 0; k < remotes_.size(); ++k) {
            const auto& s = session_.seat_state(int(k));
            Remote& r = remotes_[k];
            if (!s || (r.last_ticks && s->time_ticks <= *r.last_ticks)) continue;
            r.last_ticks = s->time_ticks;
            ++r.received;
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
}

void StudioSeats::pump_rest(std::vector<net::Outgoing>& out) {
  if (!connected_ && now_us_() >= retry_at_us_) connect();
  if (const net::ClockSync& clock = session_.clock();
      joined() && !link_.virtual_clock && clock.ready() && now_us_() - last_clock_report_us_ >= kClockReportEveryUs) {
    last_clock_report_us_ = now_us_();
    // Half the best round trip bounds the offset's error (the two ways could differ that much).
    news_ += fmt::format("studio clock: {:+.3f} ms from ours, drift {:+.1f} ppm, within ±{:.3f} ms\n", clock.offset_us() * 1e-3,
                         clock.drift_ppm(), double(clock.best_round_trip_us()) * 0.5e-3);
  }
  if (joined() && now_us_() - last_ping_us_ >= kPingEveryUs) {
    last_ping_us_ = now_us_();
    session_.ping(last_ping_us_, out);
    flush(out);
    // The pong is read as it comes (a few milliseconds at most), not a frame later: its time of
    // arrival is what the clock sync's round trip is made of.
    const uint64_t pongs_before = pongs_;
    while (pongs_ == pongs_before && now_us_() - last_ping_us_ < kPongWaitUs) pump_events(1, out);
    flush(out);
  }
  if (joined() && !models_said_ && !own_models_.empty() && session_.models_received() >= uint64_t(session_.seat_count()) + 1) {
    models_said_ = true;
    std::vector<std::optional<net::ModelInfo>> studio_seats;
    for (int k = 0; k < session_.seat_count(); ++k) studio_seats.push_back(session_.model_of_seat(k));
    const std::vector<std::string> differences = model_differences(session_.model_of_set(), studio_seats, own_models_);
    if (differences.empty()) news_ += "studio: the set and every seat's avatar here are the studio's own files\n";
    for (const std::string& line : differences) news_ += "studio: " + line + "\n";
    if (!differences.empty())
      news_ += "studio: the program and the other participants draw the studio's; give --set and --avatar the same files "
               "to see what they see\n";
  }
  if (session_.state() != reported_) {
    reported_ = session_.state();
    if (reported_ == net::ParticipantSession::State::joined) {
      news_ += fmt::format("studio: joined show '{}' at {}:{} in seat {}\n", link_.show, link_.host, link_.port,
                           char('a' + session_.seat()));
      // Seats this participant has no avatar for are not drawn; seats it has and the show has
      // not stay where they sit, silent.
      if (session_.seat_count() != int(avatars_.size()))
        news_ += fmt::format("studio: the show has {} seats and this participant {} (give --seats {}, or --set and an "
                             "--avatar a seat, to see them all)\n",
                             session_.seat_count(), avatars_.size(), session_.seat_count());
    }
    else if (reported_ == net::ParticipantSession::State::refused)
      news_ += fmt::format("studio: refused ({})\n", net::refused_reason_name(session_.refused_because().value_or(net::RefusedReason::wrong_secret)));
  }
}

std::optional<std::pair<show::HeadMode, double>> StudioSeats::head_mode(int seat) const {
  const std::optional<net::ShowConfig>& config = session_.show_config();
  if (!config || seat < 0 || seat >= int(config->seat_count)) return std::nullopt;
  return std::pair{show::HeadMode(config->head_mode[size_t(seat)]), config->blend_weight[size_t(seat)]};
}

void StudioSeats::advance(double time_s) {
  show_time_s_ = time_s;
  pump();
  // A new ShowConfig: every other seat's head posed as the show says (the performer's own body
  // takes it through head_mode()).
  if (session_.show_configs_received() != show_configs_applied_) {
    show_configs_applied_ = session_.show_configs_received();
    for (size_t k = 0; k < remotes_.size(); ++k)
      if (const auto mode = head_mode(int(k))) remotes_[k].seat.set_head_mode(mode->first, mode->second);
  }
  if (!link_.virtual_clock || !joined() || !sent_ticks_ || answered(*sent_ticks_)) return;
  // Virtual clock: the studio's tick for the last frame sent comes before this frame.
  const int64_t start_us = now_us_();
  while (connected_ && joined() && !answered(*sent_ticks_) && now_us_() - start_us < kLockstepWaitUs) pump(5);
  lockstep_wait_s_ += double(now_us_() - start_us) * 1e-6;
  if (connected_ && joined() && !answered(*sent_ticks_) && lockstep_timeouts_++ == 0)
    news_ += fmt::format("studio: no answer for t={:.2f} s within 2 s: going on without it (the show is no longer "
                         "deterministic)\n", double(*sent_ticks_) * 1e-4);
}

const gaze::GazeOutput* StudioSeats::gaze(int seat) const {
  const RemoteSeat& r = remotes_[size_t(seat)].seat;
  return r.has_face() ? &r.gaze() : nullptr;
}

const std::array<float, speech::kVisemeCount>* StudioSeats::visemes(int seat) const {
  const RemoteSeat& r = remotes_[size_t(seat)].seat;
  return r.has_face() ? &r.visemes() : nullptr;
}

void StudioSeats::pose(double time_s, int own_seat, std::vector<avatar::AvatarPose*>& poses) {
  const double now_s = double(studio_now_us()) * 1e-6;
  for (size_t k = 0; k < remotes_.size() && k < poses.size(); ++k) {
    Remote& r = remotes_[k];
    const std::optional<net::SeatState>& newest = session_.seat_state(int(k));
    if (int(k) == own_seat) {
      // The performer's own face: the newest the studio sent (its body is the performer's own).
      if (newest) r.seat.take_face(*newest);
      continue;
    }
    if (link_.virtual_clock) {
      // In step with the studio: its newest state is the one for the frame before this one.
      if (newest) r.seat.pose(*newest, time_s, *poses[k]);
      continue;
    }
    net::SeatState state;
    const net::Playout how = r.buffer.sample(now_s, state);
    if (how == net::Playout::empty) continue;
    // Nothing new past the short extrapolation (the studio lost, or the seat's performer): the
    // body is given as lost, so its solver holds it where it was, then eases it to the seat.
    if (how == net::Playout::held) without_body(state);
    r.seat.pose(state, time_s, *poses[k]);
    if (state.head) {
      if (const std::optional<glm::dquat>& last = last_heads_[k])
        largest_head_step_deg_ = std::max(largest_head_step_deg_, glm::degrees(glm::angle(*state.head * glm::inverse(*last))));
      last_heads_[k] = state.head;
    }
  }
}

void StudioSeats::send_own(const show::TrackingSample& w, double avatar_scale) {
  if (!joined()) return;
  net::Tracking t;
  // On the virtual clock the frame's show time is the studio's; live, the synced clock says.
  t.time_ticks = link_.virtual_clock ? uint32_t(std::llround(std::max(0.0, w.time_s) * 1e4))
                                     : uint32_t(std::max<int64_t>(0, studio_now_us() / 100));
  t.head = w.head;
  if (w.chest) t.chest = w.chest->orientation;
  t.left_grip = w.left_grip;
  t.right_grip = w.right_grip;
  t.avatar_scale = avatar_scale;
  t.trigger = {w.left.trigger, w.right.trigger};
  t.squeeze = {w.left.squeeze, w.right.squeeze};
  if (own_mic_) own_mic_->collect(double(t.time_ticks) * 1e-4, t);
  std::vector<net::Outgoing> out;
  // On the virtual clock every frame's tracking must arrive: the studio's step waits for it.
  if (session_.send(t, link_.virtual_clock ? net::Channel::reliable : net::Channel::unreliable, out)) {
    ++tracking_sent_;
    sent_ticks_ = t.time_ticks;
  }
  flush(out);
}

std::string StudioSeats::take_news() { return std::exchange(news_, {}); }

std::string StudioSeats::report() const {
  uint64_t received = 0, late = 0;
  for (const Remote& r : remotes_) {
    received += r.received;
    late += r.buffer.late();
  }
  std::string line = fmt::format("network: {} tracking messages sent, {} seat states received ({} late), {} packets sent",
                                 tracking_sent_, received, late, earlier_packets_sent_ + transport_->packets_sent());
  if (own_mic_)
    line += fmt::format("; the mic: {} frames sent, {} skipped", own_mic_->frames_sent(), own_mic_->frames_skipped());
  if (link_.virtual_clock)
    line += fmt::format("; in step with the studio: waited {:.1f} s in all, {} timeouts", lockstep_wait_s_, lockstep_timeouts_);
  else
    line += fmt::format("; the others' heads turned at most {:.1f}° from one frame to the next", largest_head_step_deg_);
  if (const net::ClockSync& clock = session_.clock(); clock.ready())
    line += fmt::format("; the studio's clock {:+.3f} ms from ours, drift {:+.1f} ppm, best round trip {:.3f} ms",
                        clock.offset_us() * 1e-3, clock.drift_ppm(), double(clock.best_round_trip_us()) * 1e-3);
  if (const net::Impairment* bad = transport_->impairment())
    line += fmt::format("; impaired on purpose ({}): {} dropped, {} duplicated", net::describe(*link_.impairment),
                        earlier_dropped_ + bad->dropped(), earlier_duplicated_ + bad->duplicated());
  return line;
}

}  // namespace mesen::app
