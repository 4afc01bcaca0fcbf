// SeatRecorder's bookkeeping on hand-made frame sequences: shares, complete vs censored
// looks, utterance start and end.
#include <gtest/gtest.h>

#include "gazesim/statistics.hpp"

using namespace mesen::app;
using mesen::gaze::GazeOutput;
using mesen::gaze::SpeechState;
using mesen::gaze::TargetKind;

namespace {

GazeOutput at(bool partner) {
  GazeOutput g;
  g.target.kind = partner ? TargetKind::Face : TargetKind::Averted;
  g.target.seat = 1;
  return g;
}

// Feeds `frames` frames of one state with the given at-partner flag.
void feed(SeatRecorder& r, SpeechState s, bool partner, int frames) {
  for (int i = 0; i < frames; ++i) r.add(s, at(partner));
}

}  // namespace

TEST(SeatRecorder, LooksCutByStateChangesAreCensored) {
  const auto preset = mesen::gaze::preset_paper();
  SeatRecorder r(preset, 0.01);
  feed(r, SpeechState::Listening, true, 50);    // starts with the state: censored
  feed(r, SpeechState::Listening, false, 30);   // complete averted episode of 0.30 s
  feed(r, SpeechState::Listening, true, 120);   // complete look of 1.20 s
  feed(r, SpeechState::Listening, false, 20);   // cut by the state change: not complete
  feed(r, SpeechState::Idle, false, 10);
  feed(r, SpeechState::Idle, true, 40);         // cut by the end of the run: censored
  r.finish();
  const auto& listening = r.stats()[static_cast<int>(SpeechState::Listening)];
  EXPECT_NEAR(listening.time_s, 2.2, 1e-9);
  EXPECT_NEAR(listening.at_partner_s, 1.7, 1e-9);
  EXPECT_EQ(listening.looks, 1);
  EXPECT_NEAR(listening.mean_look_ms(), 1200.0, 1e-6);
  EXPECT_EQ(listening.censored_looks, 1);
  EXPECT_EQ(listening.averts, 1);
  EXPECT_NEAR(listening.mean_averted_ms(), 300.0, 1e-6);
  EXPECT_EQ(listening.segments, 1);
  const auto& idle = r.stats()[static_cast<int>(SpeechState::Idle)];
  EXPECT_EQ(idle.looks, 0);
  EXPECT_EQ(idle.censored_looks, 1);
  EXPECT_EQ(idle.averts, 0);  // began with the state
}

TEST(SeatRecorder, LongUtterancesRecordWhereTheyBeginAndEnd) {
  const auto preset = mesen::gaze::preset_paper();
  SeatRecorder r(preset, 0.01);
  feed(r, SpeechState::Listening, true, 100);
  feed(r, SpeechState::SpeechStart, false, 100);   // begins averted
  feed(r, SpeechState::SpeakingShort, true, 400);
  feed(r, SpeechState::SpeakingLong, true, 100);   // 6 s in all
  feed(r, SpeechState::Listening, true, 50);       // ends at the partner
  feed(r, SpeechState::SpeechStart, true, 100);    // a 2 s utterance does not count
  feed(r, SpeechState::SpeakingShort, true, 100);
  feed(r, SpeechState::Idle, false, 10);
  r.finish();
  EXPECT_EQ(r.utterances().long_utterances, 1);
  EXPECT_EQ(r.utterances().began_averted, 1);
  EXPECT_EQ(r.utterances().ended_at_partner, 1);
}

TEST(ShareVariance, ShortSegmentsUseTheBernoulliBoundLongOnesTheRenewalRate) {
  const auto preset = mesen::gaze::preset_paper();
  const double r = 0.75;
  // 0.1 s of a state: R (1 − R) T².
  EXPECT_NEAR(share_variance_estimate_s2(preset, SpeechState::Listening, 0.1), r * (1 - r) * 0.01, 1e-12);
  // 1000 s: c T with c from the episode laws (L = 1.5 s, A = 0.5 s; floor 0.15 s; shape 4).
  const double L = 1.5, A = 0.5, var_L = (L - 0.15) * (L - 0.15) / 4, var_A = (A - 0.15) * (A - 0.15) / 4;
  const double c = (A * A * var_L + L * L * var_A) / ((L + A) * (L + A) * (L + A));
  EXPECT_NEAR(share_variance_estimate_s2(preset, SpeechState::Listening, 1000.0), c * 1000.0, 1e-9);
}

// The model's share follows the preset of each moment: two seconds of listening under paper,
// two under another preset after the operator's change, weigh each preset's R by its own time.
TEST(SeatRecorder, TheModelsShareFollowsAPresetChangedLive) {
  const auto paper = mesen::gaze::preset_paper();
  auto other = paper;
  other.table[static_cast<int>(SpeechState::Listening)].share_R = 0.3;
  const double r_paper = paper.gaze_for(SpeechState::Listening).share_R, r_other = 0.3;
  ASSERT_NE(r_paper, r_other);
  SeatRecorder r(paper, 0.01);
  feed(r, SpeechState::Listening, true, 200);
  r.set_preset(other);
  feed(r, SpeechState::Listening, true, 200);
  r.finish();
  const auto& listening = r.stats()[static_cast<int>(SpeechState::Listening)];
  EXPECT_NEAR(listening.expected_at_partner_s, 2.0 * r_paper + 2.0 * r_other, 1e-9);
  EXPECT_NEAR(listening.time_s, 4.0, 1e-9);
}
