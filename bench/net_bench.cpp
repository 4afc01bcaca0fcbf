// The session protocol's per-frame messages: encode and decode time (issue 13: under 2 µs a
// message), and their size on the wire with what that is at 90 Hz (budget: 48 kbit/s per seat
// each way, before ENet's and UDP's headers); and one tracking message's way through ENet on
// loopback (p50, p99). Run build/bench/net_bench.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <memory>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "mesen/net/codec.hpp"
#include "mesen/net/enet_transport.hpp"

namespace {

using namespace mesen::net;

Tracking tracking() {
  Tracking t;
  t.time_ticks = 1234;
  t.head = mesen::gaze::Pose{{0.01, 1.2, -0.03}, glm::angleAxis(0.3, glm::dvec3(0, 1, 0))};
  t.chest = glm::angleAxis(0.1, glm::dvec3(1, 0, 0));
  t.left_grip = mesen::gaze::Pose{{-0.2, 0.8, -0.3}, glm::angleAxis(-0.5, glm::dvec3(1, 0, 0))};
  t.right_grip = mesen::gaze::Pose{{0.25, 1.1, -0.35}, glm::angleAxis(0.7, glm::dvec3(0, 0, 1))};
  t.trigger = {0.1, 0.9};
  return t;
}

// With the performer's mic: the one frame most messages carry at 90 Hz.
Tracking tracking_with_mic() {
  Tracking t = tracking();
  t.mic_frames = 1;
  t.first_mic_frame = t.time_ticks / 100;
  t.mic[0] = {2e-3, 1e-4, {0.8f, 0.0f, 0.2f, 0.0f, 0.0f}};
  return t;
}

SeatState seat_state() {
  SeatState s;
  s.seat = 1;
  s.head = glm::angleAxis(0.2, glm::dvec3(0, 1, 0));
  s.chest = glm::angleAxis(0.05, glm::dvec3(0, 1, 0));
  s.left_grip = mesen::gaze::Pose{{0.1, 0.9, 1.2}, glm::angleAxis(1.0, glm::dvec3(0, 0, 1))};
  s.right_grip = s.left_grip;
  s.head_yaw_deg = 12.0;
  s.visemes = {0.9, 0, 0.1, 0, 0.2};
  return s;
}

SessionKey key() {
  SessionKey k;
  k.bytes.fill(42);
  return k;
}

void report_size(benchmark::State& state, size_t bytes) {
  state.counters["bytes"] = double(bytes);
  state.counters["kbit/s@90Hz"] = double(bytes) * 8.0 * 90.0 / 1000.0;
}

template <typename Make>
void BM_Encode(benchmark::State& state, Make make) {
  const Message m = make();
  const SessionKey k = key();
  std::array<uint8_t, kMaxPacketBytes> out{};
  size_t n = 0;
  for (auto _ : state) {
    n = encode(m, &k, out);
    benchmark::DoNotOptimize(out.data());
  }
  report_size(state, n);
}

template <typename Make>
void BM_Decode(benchmark::State& state, Make make) {
  const SessionKey k = key();
  std::array<uint8_t, kMaxPacketBytes> packet{};
  const size_t n = encode(make(), &k, packet);
  Message out;
  for (auto _ : state) {
    const DecodeError e = decode(std::span(packet).first(n), &k, out);
    benchmark::DoNotOptimize(e);
  }
  report_size(state, n);
}

BENCHMARK_CAPTURE(BM_Encode, tracking, tracking);
BENCHMARK_CAPTURE(BM_Decode, tracking, tracking);
BENCHMARK_CAPTURE(BM_Encode, tracking_with_mic, tracking_with_mic);
BENCHMARK_CAPTURE(BM_Decode, tracking_with_mic, tracking_with_mic);
BENCHMARK_CAPTURE(BM_Encode, seat_state, seat_state);
BENCHMARK_CAPTURE(BM_Decode, seat_state, seat_state);

// One tracking message from a joined participant to the studio over ENet on loopback: encoded,
// sent, flushed, polled for and decoded by the studio's session (issue 13: the latency the
// network path adds, beyond the interpolation buffer, ≤ 2 ms p99). Both ends in this thread.
void BM_LoopbackTracking(benchmark::State& state) {
  const SharedSecret secret = SharedSecret::from_passphrase("loopback bench secret, long enough to be one");
  const std::unique_ptr<Transport> studio_transport = Transport::listen("127.0.0.1", 0, 4);
  StudioConfig config;
  config.show = "bench";
  config.secret = secret;
  StudioSession studio(config);
  const std::unique_ptr<Transport> performer_transport = Transport::connect("127.0.0.1", studio_transport->port());
  ParticipantSession performer("bench", "alice", kAnySeat, secret);
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  Transport::Event e;
  std::vector<Outgoing> out;
  bool started = false;
  const auto pump_studio = [&] {
    bool tracking = false;
    while (studio_transport->poll(e, 0)) {
      if (e.kind != Transport::Event::Kind::received) continue;
      studio.receive(e.peer, e.packet, std::chrono::duration<double>(Clock::now() - start).count(), out);
      tracking = tracking || (e.packet.size() > 1 && e.packet[1] == uint8_t(MessageType::tracking));
    }
    for (const Outgoing& o : out) studio_transport->send(o);
    out.clear();
    studio_transport->flush();
    return tracking;
  };
  while (performer.state() != ParticipantSession::State::joined && Clock::now() - start < std::chrono::seconds(5)) {
    pump_studio();
    while (performer_transport->poll(e, 1)) {
      if (e.kind == Transport::Event::Kind::connected && !started) {
        performer.start(out);
        started = true;
      }
      if (e.kind == Transport::Event::Kind::received) performer.receive(e.packet, 0, out);
    }
    for (const Outgoing& o : out) performer_transport->send(o);
    out.clear();
    performer_transport->flush();
  }
  if (performer.state() != ParticipantSession::State::joined) {
    state.SkipWithError("the participant did not join the studio on loopback");
    return;
  }
  std::vector<double> one_way_us;
  one_way_us.reserve(100000);
  Tracking t = tracking();
  for (auto _ : state) {
    const Clock::time_point sent = Clock::now();
    ++t.time_ticks;
    performer.send(t, Channel::unreliable, out);
    for (const Outgoing& o : out) performer_transport->send(o);
    out.clear();
    performer_transport->flush();
    while (!pump_studio() && Clock::now() - sent < std::chrono::seconds(1)) {
    }
    one_way_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - sent).count());
  }
  std::sort(one_way_us.begin(), one_way_us.end());
  state.counters["p50_us"] = one_way_us[one_way_us.size() / 2];
  state.counters["p99_us"] = one_way_us[one_way_us.size() * 99 / 100];
  state.counters["max_us"] = one_way_us.back();
}

BENCHMARK(BM_LoopbackTracking)->Iterations(5000);

}  // namespace

BENCHMARK_MAIN();
