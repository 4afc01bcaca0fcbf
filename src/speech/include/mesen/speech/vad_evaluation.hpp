// Scoring detected speech against labels, per seat, in 10 ms frames: precision, recall, F1,
// miss, false alarm, crosstalk false alarm, onset/offset latency, decision flips.
#pragma once

#include <string>
#include <vector>

#include "mesen/speech/voice_activity.hpp"

namespace mesen::speech {

struct SeatScore {
  double precision = 0.0;
  double recall = 0.0;
  double f1 = 0.0;
  double miss = 0.0;          // labelled speech frames not detected / labelled speech frames
  double false_alarm = 0.0;   // detected frames outside speech / frames outside speech
  double crosstalk_false_alarm = 0.0;  // detected while only another seat speaks / such frames
  double onset_median_ms = 0.0;
  double onset_p95_ms = 0.0;
  double offset_median_ms = 0.0;
  double offset_p95_ms = 0.0;
  double flips_per_min = 0.0;
  int onsets_matched = 0;
  int onsets_labelled = 0;
};

// Frame i covers [i, i + 1) × frame_s; a frame is speech if its centre lies in an interval.
std::vector<std::vector<bool>> frames_of(const VoiceActivity& activity, int seats, long frames, double frame_s);

// Scores `detected` against `labels` for every seat of the labels. Onset latency: for each
// labelled onset, the first detected onset within [−100 ms, +500 ms] of it; offsets alike.
std::vector<SeatScore> score(const VoiceActivity& labels, const VoiceActivity& detected, double length_s,
                             double frame_s = 0.010);

}  // namespace mesen::speech
