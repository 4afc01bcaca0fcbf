#include "studio/studio_run.hpp"

#include <atomic>
#include <chrono>
#include <csignal>

#include <fmt/format.h>

#include "cli/usage_error.hpp"
#include "mesen/net/enet_transport.hpp"
#include "participant/conversation_feed.hpp"
#include "showrender/show_moment.hpp"
#include "showrender/show_scene.hpp"
#include "studio/seat_state_of.hpp"

namespace mesen::app {
namespace {

using Clock = std::chrono::steady_clock;
std::atomic<bool> studio_stop{false};
extern "C" void on_studio_stop(int) { studio_stop = true; }

char seat_letter(int seat) { return static_cast<char>('a' + seat); }

}  // namespace

void run_studio(const StudioOptions& options) {
  if (options.secret.empty() && !net::is_loopback(options.listen_host))
    throw cli::UsageError(fmt::format("--listen {}: a studio without a secret listens on this machine only (127.0.0.1); give "
                                      "--secret-file to take participants from the network",
                                      options.listen_host));
  const ShowModels models = load_show_models(bundled_set_path(), bundled_avatar_paths());
  const std::vector<avatar::AvatarPose> seated = seated_poses(models, {});
  speech::AudioClip clip = read_conversation(options.conversation, models.avatars.size());
  const int rate_hz = clip.sample_rate_hz;
  ConversationFeed feed(std::move(clip), conversation_setup(models.set, models.avatars, seated, rate_hz, options.seed));

  net::StudioConfig config;
  config.show = options.show;
  config.secret = net::SharedSecret::from_passphrase(options.secret);
  config.seats = int(models.avatars.size());
  net::StudioSession session(config);
  std::unique_ptr<net::Transport> transport;
  try {
    transport = net::Transport::listen(options.listen_host, options.port, size_t(net::kMaxSeats) * 2);
  } catch (const std::runtime_error& e) {
    throw cli::UsageError(fmt::format("--listen: {}", e.what()));
  }
  fmt::print("studio: show '{}' with {} seats on {}:{}{}\n", options.show, config.seats, options.listen_host, transport->port(),
             options.secret.empty() ? " (no secret: this machine only)" : "");
  std::fflush(stdout);

  studio_stop = false;
  const auto previous_int = std::signal(SIGINT, on_studio_stop);
  const auto previous_term = std::signal(SIGTERM, on_studio_stop);
  const Clock::time_point start = Clock::now();
  const double period_s = 1.0 / options.rate_hz;
  double next_tick_s = 0.0;
  uint64_t ticks = 0, states_sent = 0, tracking_received = 0;
  std::vector<net::Outgoing> out;
  std::vector<std::optional<uint32_t>> seen(models.avatars.size());
  net::Transport::Event event;
  for (;;) {
    const double now_s = std::chrono::duration<double>(Clock::now() - start).count();
    if (studio_stop || (options.seconds && now_s >= *options.seconds)) break;
    if (now_s < next_tick_s) {
      // Packets until the next tick, one poll at a time, never waiting past the tick.
      out.clear();
      if (!transport->poll(event, uint32_t(std::max(0.0, (next_tick_s - now_s) * 1000.0)))) continue;
      const double at_s = std::chrono::duration<double>(Clock::now() - start).count();
      if (event.kind == net::Transport::Event::Kind::received) {
        session.receive(event.peer, event.packet, at_s, out);
        if (event.packet.size() > 1 && event.packet[1] == uint8_t(net::MessageType::tracking)) ++tracking_received;
      } else if (event.kind == net::Transport::Event::Kind::disconnected) {
        session.disconnected(event.peer);
      }
      for (const net::Outgoing& o : out) transport->send(o);
      continue;
    }
    // A tick is due: it comes before any more packets, so a busy network cannot hold the show up.
    next_tick_s = std::max(next_tick_s + period_s, now_s - period_s);  // after a stall, no burst of ticks
    ++ticks;
    feed.advance_to(now_s);
    for (size_t k = 0; k < seen.size(); ++k) {
      const std::optional<uint32_t> peer = session.peer_in_seat(int(k));
      if (peer != seen[k]) {
        fmt::print("t={:.2f} s: seat {} {}\n", now_s, seat_letter(int(k)),
                   peer ? "joined by '" + session.performer_in_seat(int(k)) + "'" : std::string("left (kept for its performer)"));
        std::fflush(stdout);
        seen[k] = peer;
      }
    }
    const uint32_t ticks_100us = uint32_t(std::llround(now_s * 1e4));
    out.clear();
    for (size_t k = 0; k < models.avatars.size(); ++k) {
      const net::SeatState state = seat_state_of(int(k), ticks_100us, session.tracking(int(k)), feed);
      for (size_t to = 0; to < seen.size(); ++to)
        if (seen[to] && session.send(*seen[to], state, net::Channel::unreliable, out)) ++states_sent;
    }
    for (const net::Outgoing& o : out) transport->send(o);
    transport->flush();
  }
  std::signal(SIGINT, previous_int);
  std::signal(SIGTERM, previous_term);
  fmt::print("studio: {} ticks, {} seat states sent, {} tracking messages received, {} packets rejected, {} joins refused\n",
             ticks, states_sent, tracking_received, session.rejects().total(), session.refused_joins());
}

}  // namespace mesen::app
