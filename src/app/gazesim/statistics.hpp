// What gaze-sim measures, per seat and speech state: share of time at the partner, look and
// averted episode lengths (censored when a state change cuts them), shifts and blinks; and per
// utterance, where the speaker looks at its start and end (Kendon 1967).
#pragma once

#include <array>
#include <vector>

#include "mesen/gaze/preset.hpp"
#include "mesen/gaze/types.hpp"

namespace mesen::app {

struct StateStats {
  double time_s = 0.0;
  double at_partner_s = 0.0;
  double expected_at_partner_s = 0.0;  // the model's share of time_s, by the preset of each moment
  int segments = 0;                 // separate stretches of time in this state
  double share_variance_s2 = 0.0;   // estimate of Var(time at partner), summed over segments
  int looks = 0;                    // complete looks (begun and ended by the process)
  double look_s = 0.0;
  int censored_looks = 0;           // looks cut by a state change (or the end of the run)
  int averts = 0;                   // complete averted episodes
  double avert_s = 0.0;
  int shifts = 0;
  double shift_amplitude_deg = 0.0;  // summed
  int blinks = 0;
  int large_shifts = 0;             // over 33° (Evinger et al. 1994)
  int large_shifts_with_blink = 0;  // ... with a blink starting, or the lids already closed

  double share() const { return time_s > 0.0 ? at_partner_s / time_s : 0.0; }
  double mean_look_ms() const { return looks > 0 ? 1000.0 * look_s / looks : 0.0; }
  double mean_averted_ms() const { return averts > 0 ? 1000.0 * avert_s / averts : 0.0; }
  double per_min(int count) const { return time_s > 0.0 ? 60.0 * count / time_s : 0.0; }
  double mean_shift_deg() const { return shifts > 0 ? shift_amplitude_deg / shifts : 0.0; }
  // Four standard deviations of the share, from the time spent in the state.
  double share_tolerance() const;
  void add(const StateStats& other);
};

struct UtteranceStats {
  int long_utterances = 0;       // ≥ 5 s
  int began_averted = 0;         // the speaker's target at onset was not the partner
  int ended_at_partner = 0;      // ... at the first frame after the utterance, the partner
};

struct SimulationStats {
  std::vector<std::array<StateStats, gaze::kSpeechStateCount>> per_seat;
  UtteranceStats utterances;
  double length_s = 0.0;

  StateStats state_total(gaze::SpeechState state) const;  // summed over seats
};

// Estimate of the variance of the time at the partner within one stretch of T seconds of
// a state: min(R (1 − R) T², c T), c being the alternating renewal process's asymptotic
// variance rate (A² σ_L² + L² σ_A²) / (L + A)³.
double share_variance_estimate_s2(const gaze::GazePreset& preset, gaze::SpeechState state,
                               double segment_s);

// Folds frames of one seat into StateStats; frames come in time order at a fixed step.
class SeatRecorder {
 public:
  SeatRecorder(const gaze::GazePreset& preset, double dt_s);
  void add(gaze::SpeechState state, const gaze::GazeOutput& out);
  // The seat's preset from the next frame on (the operator's live change); it must outlive this.
  void set_preset(const gaze::GazePreset& preset);
  // Closes the episode and segment in progress.
  void finish();
  const std::array<StateStats, gaze::kSpeechStateCount>& stats() const { return stats_; }
  const UtteranceStats& utterances() const { return utterances_; }

 private:
  void close_run(bool censored);
  void close_segment();

  const gaze::GazePreset* preset_;
  double dt_s_;
  std::array<StateStats, gaze::kSpeechStateCount> stats_{};
  UtteranceStats utterances_;
  long frame_ = 0;
  bool have_previous_ = false;
  gaze::SpeechState state_ = gaze::SpeechState::Idle;
  long segment_start_ = 0;
  bool at_partner_ = false;
  long run_start_ = 0;
  bool run_censored_start_ = true;
  long utterance_start_ = -1;
  bool utterance_began_averted_ = false;
  bool utterance_was_long_ = false;  // reached SpeakingLong
};

}  // namespace mesen::app
