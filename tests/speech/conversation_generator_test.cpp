// The generated conversation has the shape it promises: turns, pauses, overlaps, backchannels.
#include <gtest/gtest.h>

#include <algorithm>

#include "mesen/speech/conversation_generator.hpp"

using namespace mesen::speech;

namespace {

double total_s(const std::vector<Interval>& v) {
  double t = 0;
  for (const Interval& i : v) t += i.length_s();
  return t;
}

// Time in which two or more seats speak, sampled at 10 ms.
double overlap_s(const VoiceActivity& a) {
  ActivityCursor c(a);
  double t = 0;
  for (double s = 0; s < a.length_s; s += 0.01) {
    int n = 0;
    for (int k = 0; k < a.seats(); ++k) n += c.speaking(k, s) ? 1 : 0;
    if (n >= 2) t += 0.01;
  }
  return t;
}

}  // namespace

TEST(ConversationGenerator, SameSeedSameConversation) {
  ConversationShape shape;
  shape.length_s = 300;
  shape.seed = 42;
  const VoiceActivity a = generate_conversation(shape), b = generate_conversation(shape);
  ASSERT_EQ(a.per_seat[0].size(), b.per_seat[0].size());
  for (std::size_t i = 0; i < a.per_seat[0].size(); ++i) EXPECT_EQ(a.per_seat[0][i].start_s, b.per_seat[0][i].start_s);
  shape.seed = 43;
  const VoiceActivity c = generate_conversation(shape);
  EXPECT_NE(a.per_seat[0].front().end_s, c.per_seat[0].front().end_s);
}

TEST(ConversationGenerator, BothSpeakMostOfTheTimeWithSomeOverlap) {
  ConversationShape shape;
  shape.length_s = 1800;
  const VoiceActivity a = generate_conversation(shape);
  ASSERT_EQ(a.seats(), 2);
  const double s0 = total_s(a.per_seat[0]), s1 = total_s(a.per_seat[1]);
  EXPECT_GT(s0, 0.3 * a.length_s);
  EXPECT_GT(s1, 0.3 * a.length_s);
  const double overlap = overlap_s(a) / (s0 + s1 - overlap_s(a));
  EXPECT_GT(overlap, 0.02);  // overlapping turn starts and backchannels
  EXPECT_LT(overlap, 0.25);
  for (const auto& seat : a.per_seat)
    for (const Interval& i : seat) {
      EXPECT_GE(i.start_s, 0.0);
      EXPECT_LE(i.end_s, a.length_s + 1e-9);
    }
}

TEST(ConversationGenerator, HasLongTurnsAndShortBackchannels) {
  ConversationShape shape;
  shape.length_s = 1200;
  const VoiceActivity a = generate_conversation(shape);
  int long_turns = 0, short_ones = 0;
  for (const auto& seat : a.per_seat)
    for (const Interval& i : seat) {
      long_turns += i.length_s() >= 5.0 ? 1 : 0;
      short_ones += i.length_s() < 0.7 ? 1 : 0;
    }
  EXPECT_GT(long_turns, 20);
  EXPECT_GT(short_ones, 20);
}

TEST(ConversationGenerator, ThreeSeatsAllTakeTurns) {
  ConversationShape shape;
  shape.seats = 3;
  shape.length_s = 900;
  const VoiceActivity a = generate_conversation(shape);
  ASSERT_EQ(a.seats(), 3);
  for (const auto& seat : a.per_seat) EXPECT_GT(total_s(seat), 0.15 * a.length_s);
}

// A minute of three seats: everyone holds the floor (a turn of 1 s or more) at least once, for
// every seed tried; the floor goes more often to whoever has waited longest.
TEST(ConversationGenerator, ThreeSeatsEachSpeakInAShortShow) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    ConversationShape shape;
    shape.seats = 3;
    shape.length_s = 60.0;
    shape.seed = seed;
    const VoiceActivity a = generate_conversation(shape);
    for (int k = 0; k < 3; ++k) {
      const auto& turns = a.per_seat[size_t(k)];
      EXPECT_TRUE(std::any_of(turns.begin(), turns.end(), [](const Interval& i) { return i.length_s() >= 1.0; }))
          << "seed " << seed << ": seat " << k << " never holds the floor";
    }
  }
}
