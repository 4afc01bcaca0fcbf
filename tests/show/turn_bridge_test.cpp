// A turn through its short pauses: held while the voice has been quiet under the bridge, ended
// by a longer pause, and at once when someone else takes the floor.
#include <gtest/gtest.h>

#include <array>

#include "mesen/show/turn_bridge.hpp"

namespace mesen::show {
namespace {

constexpr double kHopS = 0.01;

// Seat 0 voiced over [0, 1) and from resume_s for a second; its flag (with the detector's 250 ms
// hangover) off a hangover after the voice; seat 1 speaking over other_from_s… if given.
struct Script {
  double resume_s = 1.5;
  double other_from_s = 1e9;
};

std::vector<std::array<bool, 2>> run(const Script& script, double bridge_s) {
  TurnBridge bridge(2, bridge_s);
  std::array<speech::VoiceFrame, 2> frames{};
  std::vector<std::array<bool, 2>> turns;
  for (int hop = 0; hop < 400; ++hop) {
    const double t = hop * kHopS;
    const bool voiced = t < 1.0 || (t >= script.resume_s && t < script.resume_s + 1.0);
    if (voiced) frames[0].voiced_until_s = t + kHopS;
    frames[0].speaking = voiced || t - frames[0].voiced_until_s < 0.25;
    frames[1].speaking = t >= script.other_from_s && t < script.other_from_s + 0.5;
    if (frames[1].speaking) frames[1].voiced_until_s = t + kHopS;
    const std::span<const bool> turn = bridge.update(t + kHopS, frames);
    turns.push_back({turn[0], turn[1]});
  }
  return turns;
}

int first_off_after(const std::vector<std::array<bool, 2>>& turns, int seat, double t_s) {
  for (size_t i = size_t(t_s / kHopS); i < turns.size(); ++i)
    if (!turns[i][size_t(seat)]) return int(i);
  return -1;
}

TEST(TurnBridge, AHalfSecondPauseIsBridged) {
  const auto turns = run({.resume_s = 1.5}, 0.7);
  for (int i = 0; i < 250; ++i) ASSERT_TRUE(turns[size_t(i)][0]) << "hop " << i;  // one turn, 0 … 2.5 s
  EXPECT_NEAR(first_off_after(turns, 0, 2.5), 250 + 70, 1);  // 0.7 s after the voice ended at 2.5 s (a hop either way)
}

TEST(TurnBridge, ALongerPauseEndsTheTurn) {
  const auto turns = run({.resume_s = 2.0}, 0.7);
  EXPECT_NEAR(first_off_after(turns, 0, 0.5), 100 + 70, 1);  // 0.7 s after the voice ended at 1 s
  EXPECT_TRUE(turns[200][0]);  // the next turn
}

TEST(TurnBridge, SomeoneTakingTheFloorEndsTheTurnAtOnce) {
  const auto turns = run({.resume_s = 1.5, .other_from_s = 1.3}, 0.7);
  EXPECT_TRUE(turns[125][0]);   // pausing, bridged, while nobody else speaks
  EXPECT_FALSE(turns[130][0]);  // seat 1 speaks at 1.3 s: seat 0's turn is over
  EXPECT_TRUE(turns[130][1]);
  EXPECT_TRUE(turns[150][0]);   // and seat 0 starts a new one
}

TEST(TurnBridge, NoBridgeIsTheDetectorsFlag) {
  const auto turns = run({.resume_s = 1.5}, 0.0);
  EXPECT_FALSE(turns[130][0]);  // the flag went off at 1.25 s
  EXPECT_EQ(first_off_after(turns, 0, 0.5), 125);
}

}  // namespace
}  // namespace mesen::show
