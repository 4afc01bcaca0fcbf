// The clock sync recovers a studio clock 5 ms ahead and 50 ppm fast from exchanges with uneven
// delays (one-way 100 µs plus exponential queueing, independent each way), within 100 µs and
// 5 ppm (an error under 100 µs, a tenth of issue 13's 1 ms); the jitter buffer plays evenly sent samples that arrive unevenly without a step, grows
// its delay with the jitter (capped at 100 ms), extrapolates over a short gap and then holds.
#include <gtest/gtest.h>

#include <random>

#include "mesen/net/clock_sync.hpp"
#include "mesen/net/jitter_buffer.hpp"

namespace mesen::net {
namespace {

TEST(ClockSync, RecoversOffsetAndDriftFromUnevenExchanges) {
  std::mt19937 rng(11);
  std::exponential_distribution<double> queueing(1.0 / 400.0);  // mean 400 µs
  const double offset_us = 5000.0, drift = 50e-6;
  const auto studio_at = [&](double local_us) { return local_us + offset_us + drift * local_us; };
  ClockSync sync;
  EXPECT_FALSE(sync.ready());
  EXPECT_EQ(sync.studio_from_local_us(1000), 1000);  // its own clock until it knows better
  double local_us = 1e6;
  for (int i = 0; i < 200; ++i, local_us += 100'000.0) {  // every 100 ms, 20 s
    const double up = 100.0 + queueing(rng), down = 100.0 + queueing(rng), studio_busy = 20.0;
    ClockExchange e;
    e.participant_send_us = int64_t(local_us);
    e.studio_receive_us = int64_t(studio_at(local_us + up));
    e.studio_send_us = int64_t(studio_at(local_us + up + studio_busy));
    e.participant_receive_us = int64_t(local_us + up + studio_busy + down);
    sync.add(e);
  }
  ASSERT_TRUE(sync.ready());
  for (const double t : {local_us, local_us + 1e6}) {  // now, and a second ahead
    const double error_us = double(sync.studio_from_local_us(int64_t(t))) - studio_at(t);
    EXPECT_LT(std::abs(error_us), 100.0) << "at " << t;  // issue 13: under 1 ms on loopback
    EXPECT_NEAR(double(sync.local_from_studio_us(int64_t(studio_at(t)))), t, 100.0);
  }
  EXPECT_NEAR(sync.drift_ppm(), 50.0, 5.0);
  EXPECT_GE(sync.best_round_trip_us(), 200);
  // A reading out of order (a negative round trip) is no evidence.
  ClockSync strict;
  strict.add({1000, 0, 0, 900});
  EXPECT_FALSE(strict.ready());
}

double lerp(const double& a, const double& b, double u) { return a + (b - a) * u; }

TEST(JitterBuffer, PlaysUnevenArrivalsEvenly) {
  // A ramp of 1 per second sent at 90 Hz, arriving 2 to 22 ms late at random.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> late(0.002, 0.022);
  JitterBuffer<double> buffer(lerp);
  const double period = 1.0 / 90.0;
  double worst_step = 0.0, previous = -1.0;
  std::vector<std::pair<double, double>> arrivals;  // arrival time, sent time
  for (int i = 0; i < 900; ++i) arrivals.push_back({i * period + late(rng), i * period});
  std::sort(arrivals.begin(), arrivals.end());
  size_t next = 0;
  int interpolated = 0;
  for (double now = 0.0; now < 9.5; now += period) {
    while (next < arrivals.size() && arrivals[next].first <= now) {
      buffer.push(arrivals[next].second, arrivals[next].first, arrivals[next].second);
      ++next;
    }
    double value = 0.0;
    const Playout p = buffer.sample(now, value);
    if (p == Playout::empty) continue;
    if (p == Playout::interpolated) ++interpolated;
    if (previous >= 0.0 && now > 1.0 && now < 9.9) worst_step = std::max(worst_step, std::abs(value - previous));
    previous = value;
  }
  EXPECT_GT(interpolated, 800);
  // Even playout: no frame moves the ramp by much more than one frame's worth (1/90).
  EXPECT_LT(worst_step, 2.0 * period);
  EXPECT_GT(buffer.delay_s(), 2.0 * period);  // grown past two intervals by the jitter
  EXPECT_LE(buffer.delay_s(), 0.1);
  EXPECT_GT(buffer.late(), 0u);  // reordered arrivals: the older one of a swapped pair is dropped
}

TEST(JitterBuffer, ExtrapolatesOverAShortGapThenHolds) {
  JitterBuffer<double> buffer(lerp);
  const double period = 0.02;
  for (int i = 0; i <= 10; ++i) buffer.push(i * period, i * period, double(i));  // no jitter: delay 2 periods
  EXPECT_NEAR(buffer.delay_s(), 0.04, 1e-9);
  double value = 0.0;
  EXPECT_EQ(buffer.sample(0.2, value), Playout::interpolated);
  EXPECT_NEAR(value, 8.0, 1e-9);
  EXPECT_EQ(buffer.sample(0.27, value), Playout::extrapolated);  // 30 ms past the newest (0.2 s)
  EXPECT_NEAR(value, 11.5, 1e-9);
  EXPECT_EQ(buffer.sample(0.5, value), Playout::held);  // 260 ms past: held where 50 ms took it
  EXPECT_NEAR(value, 12.5, 1e-9);
  JitterBuffer<double> capped(lerp);
  for (int i = 0; i < 50; ++i) capped.push(i * 0.01, i * 0.01 + (i % 2 ? 0.2 : 0.0), 0.0);  // wild jitter
  EXPECT_DOUBLE_EQ(capped.delay_s(), 0.1);
}

}  // namespace
}  // namespace mesen::net
