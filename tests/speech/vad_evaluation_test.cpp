// Scoring against hand-counted frames.
#include <gtest/gtest.h>

#include "mesen/speech/vad_evaluation.hpp"

using namespace mesen::speech;

TEST(VadEvaluation, FrameCountsGivePrecisionRecallAndCrosstalkFalseAlarm) {
  VoiceActivity labels, detected;
  labels.per_seat = {{{1.0, 2.0}}, {{3.0, 4.0}}};
  labels.seat_names = {"seat0", "seat1"};
  // Seat 0: detects 1.02–2.10 (2 frames late, 10 frames long), and 3.5–3.6 while seat 1 speaks.
  detected.per_seat = {{{1.02, 2.10}, {3.5, 3.6}}, {{3.0, 4.0}}};
  const auto s = score(labels, detected, 5.0);
  // Seat 0: 100 labelled frames, 98 hit; false: 10 after + 10 in crosstalk = 20 of 400.
  EXPECT_NEAR(s[0].recall, 0.98, 1e-9);
  EXPECT_NEAR(s[0].precision, 98.0 / 118.0, 1e-9);
  EXPECT_NEAR(s[0].false_alarm, 20.0 / 400.0, 1e-9);
  EXPECT_NEAR(s[0].crosstalk_false_alarm, 10.0 / 100.0, 1e-9);
  EXPECT_NEAR(s[0].onset_median_ms, 20.0, 1e-6);
  EXPECT_NEAR(s[0].offset_median_ms, 100.0, 1e-6);
  EXPECT_EQ(s[0].onsets_matched, 1);
  EXPECT_NEAR(s[1].f1, 1.0, 1e-12);
  // 4 flips for seat 0 in 5 s = 48 per minute.
  EXPECT_NEAR(s[0].flips_per_min, 48.0, 1e-9);
}
