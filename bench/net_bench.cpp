// The session protocol's per-frame messages: encode and decode time (issue 13: under 2 µs a
// message), and their size on the wire with what that is at 90 Hz (budget: 48 kbit/s per seat
// each way, before ENet's and UDP's headers). Run build/bench/net_bench.
#include <benchmark/benchmark.h>

#include <array>

#include <glm/gtc/quaternion.hpp>

#include "mesen/net/codec.hpp"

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

}  // namespace

BENCHMARK_MAIN();
