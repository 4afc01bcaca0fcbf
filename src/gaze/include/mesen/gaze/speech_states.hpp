// Speech states from each person's voice activity (GAZE_MODEL.md §2 definitions, §4
// yielding). The voice activity is taken after the VAD's hangover: a pause shorter than the
// hangover never reaches here, so it never breaks an utterance.
#pragma once

#include <span>
#include <vector>

#include "mesen/gaze/types.hpp"

namespace mesen::gaze {

struct SpeechStateRules {
  double speech_start_s = 1.0;          // speech start lasts this long after onset
  double long_after_s = 5.0;            // speaking becomes "≥ 5 s" after this long
  bool turn_yielding = false;           // §4: former speaker yields after an utterance ends
  double yielding_s = 1.0;
  double yielding_min_utterance_s = 1.0;  // backchannels shorter than this do not yield
};

class SpeechStateTracker {
 public:
  SpeechStateTracker(int seats, SpeechStateRules rules);
  // A seat's rules from its next update on (a seat's own gaze preset sets its turn-yielding).
  void set_rules(int seat, const SpeechStateRules& rules) { rules_.at(size_t(seat)) = rules; }

  // speaking[k]: seat k's voice activity at time t_s; t_s never decreases.
  void update(double t_s, std::span<const bool> speaking);

  SpeechState state(int seat) const { return states_[seat]; }
  std::span<const SpeechState> states() const { return states_; }
  int seats() const { return static_cast<int>(states_.size()); }

 private:
  std::vector<SpeechStateRules> rules_;  // per seat
  std::vector<bool> speaking_;
  std::vector<double> onset_s_;
  std::vector<double> yield_until_s_;
  std::vector<SpeechState> states_;
};

}  // namespace mesen::gaze
