// The bad network on purpose: its chances and delays as specified, seeded, reordering what it
// delays by different amounts; its spec's text refused by part; and over real UDP, the
// unreliable channel's messages lost at the rate asked while the handshake still goes through.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "mesen/net/enet_transport.hpp"
#include "mesen/net/impairment.hpp"

namespace mesen::net {
namespace {

std::vector<uint8_t> numbered(uint32_t n) { return {uint8_t(n), uint8_t(n >> 8), uint8_t(n >> 16), uint8_t(n >> 24)}; }
uint32_t number_of(const std::vector<uint8_t>& p) { return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24; }

struct Delivery {
  uint32_t number;
  int64_t late_us;
};

// 10,000 packets 1 ms apart through the impairment, taken as they fall due.
std::vector<Delivery> run(const ImpairmentSpec& spec, Impairment* keep = nullptr) {
  Impairment impairment(spec);
  std::vector<Delivery> out;
  uint32_t peer = 0;
  std::vector<uint8_t> packet;
  for (int64_t t_us = 0; t_us < 10'000'000 + 1'000'000; t_us += 100) {
    if (t_us % 1000 == 0 && t_us < 10'000'000) impairment.arrive(7, numbered(uint32_t(t_us / 1000)), t_us);
    while (impairment.take_due(t_us, peer, packet)) {
      EXPECT_EQ(peer, 7u);
      out.push_back({number_of(packet), t_us - int64_t(number_of(packet)) * 1000});
    }
  }
  if (keep) *keep = impairment;
  return out;
}

TEST(NetImpairment, LosesDuplicatesAndDelaysAtTheRatesAsked) {
  ImpairmentSpec spec;
  spec.loss = 0.1;
  spec.duplicate = 0.05;
  spec.delay_ms = 20.0;
  spec.jitter_ms = 50.0;
  Impairment counted(spec);
  const std::vector<Delivery> got = run(spec, &counted);
  EXPECT_NEAR(double(counted.dropped()) / 10'000.0, 0.10, 0.01);
  EXPECT_NEAR(double(counted.duplicated()) / 10'000.0, 0.05 * 0.9, 0.01);
  EXPECT_EQ(got.size(), 10'000u - counted.dropped() + counted.duplicated());
  double sum_ms = 0.0;
  int overtaken = 0;
  for (size_t i = 0; i < got.size(); ++i) {
    ASSERT_GE(got[i].late_us, 20'000);
    ASSERT_LE(got[i].late_us, 70'100);  // delay + jitter, and the 0.1 ms step of the loop
    sum_ms += double(got[i].late_us) * 1e-3;
    if (i > 0 && got[i].number < got[i - 1].number) ++overtaken;
  }
  EXPECT_NEAR(sum_ms / double(got.size()), 45.0, 1.5);  // 20 + a uniform 0…50
  EXPECT_GT(overtaken, 1000);  // 50 ms of jitter on 1 ms spacing reorders most of them
}

TEST(NetImpairment, TheSameSeedGivesTheSameNetwork) {
  ImpairmentSpec spec;
  spec.loss = 0.2;
  spec.jitter_ms = 30.0;
  const std::vector<Delivery> a = run(spec), b = run(spec);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) ASSERT_TRUE(a[i].number == b[i].number && a[i].late_us == b[i].late_us) << i;
  spec.seed = 2;
  const std::vector<Delivery> c = run(spec);
  bool differs = c.size() != a.size();
  for (size_t i = 0; !differs && i < a.size(); ++i) differs = a[i].number != c[i].number;
  EXPECT_TRUE(differs);
}

TEST(NetImpairment, NothingAskedIsNothingDone) {
  const std::vector<Delivery> got = run(ImpairmentSpec{});
  ASSERT_EQ(got.size(), 10'000u);
  for (size_t i = 0; i < got.size(); ++i) ASSERT_TRUE(got[i].number == i && got[i].late_us == 0) << i;
}

TEST(NetImpairment, TheSpecIsReadAndItsMistakesNamed) {
  std::string error;
  const auto spec = parse_impairment("loss=0.1,jitter_ms=50,delay_ms=5,duplicate=0.01,seed=3", error);
  ASSERT_TRUE(spec) << error;
  EXPECT_DOUBLE_EQ(spec->loss, 0.1);
  EXPECT_DOUBLE_EQ(spec->jitter_ms, 50.0);
  EXPECT_DOUBLE_EQ(spec->delay_ms, 5.0);
  EXPECT_DOUBLE_EQ(spec->duplicate, 0.01);
  EXPECT_EQ(spec->seed, 3u);
  EXPECT_EQ(describe(*spec), "10% loss, 1% duplicated, 5 ms delay + 0–50 ms jitter (seed 3)");
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"loss=1.5", "loss: 1.5 is outside 0…1"},
      {"loss=x", "loss: 'x' is not a number"},
      {"loss", "'loss': expected key=value"},
      {"lag_ms=5", "'lag_ms' is not a key"},
      {"loss=0.1,loss=0.2", "'loss' is given twice"},
      {"jitter_ms=nan", "jitter_ms: 'nan' is not a number"},
      {"seed=1.5", "seed: 1.5 is not a whole number"},
  };
  for (const auto& [text, message] : bad) {
    error.clear();
    EXPECT_FALSE(parse_impairment(text, error)) << text;
    EXPECT_THAT(error, testing::HasSubstr(message)) << text;
  }
}

TEST(NetImpairment, OverUdpTheUnreliableChannelLosesAndTheReliableOneDoesNot) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  const auto now_us = [start] { return int64_t(std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - start).count()); };
  auto studio = Transport::listen("127.0.0.1", 0, 2);
  ImpairmentSpec spec;
  spec.loss = 0.3;
  spec.jitter_ms = 5.0;
  studio->impair(spec, now_us);
  auto participant = Transport::connect("127.0.0.1", studio->port());
  Transport::Event e;
  bool connected = false;
  uint32_t peer = 0;
  while ((!connected || peer == 0) && now_us() < 5'000'000) {
    if (participant->poll(e, 1) && e.kind == Transport::Event::Kind::connected) connected = true;
    if (studio->poll(e, 1) && e.kind == Transport::Event::Kind::connected) peer = e.peer;
  }
  ASSERT_TRUE(connected && peer != 0);
  for (uint32_t n = 0; n < 1000; ++n) {
    Outgoing o;
    o.peer = 0;
    o.channel = n % 10 == 0 ? Channel::reliable : Channel::unreliable;
    const std::vector<uint8_t> bytes = numbered(n);
    std::copy(bytes.begin(), bytes.end(), o.bytes.begin());
    o.size = bytes.size();
    participant->send(o);
    if (n % 50 == 0) participant->flush();
  }
  participant->flush();
  // Everything that will come has come once nothing has for half a second.
  int reliable = 0, unreliable = 0;
  int64_t last_us = now_us();
  while (now_us() - last_us < 500'000 && now_us() < 10'000'000) {
    participant->poll(e, 0);
    if (studio->poll(e, 2) && e.kind == Transport::Event::Kind::received) {
      (number_of(e.packet) % 10 == 0 ? reliable : unreliable) += 1;
      last_us = now_us();
    }
  }
  EXPECT_EQ(reliable, 100);  // every reliable one
  ASSERT_NE(studio->impairment(), nullptr);
  const double lost = double(studio->impairment()->dropped());
  EXPECT_NEAR(lost / 900.0, 0.3, 0.06);
  EXPECT_EQ(unreliable, 900 - int(lost));  // the rest came, late or not
}

}  // namespace
}  // namespace mesen::net
