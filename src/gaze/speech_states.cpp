// Per-seat speech states, recomputed at every update from onsets and offsets.
#include "mesen/gaze/speech_states.hpp"

#include <limits>

namespace mesen::gaze {

SpeechStateTracker::SpeechStateTracker(int seats, SpeechStateRules rules)
    : rules_(size_t(seats), rules),
      speaking_(seats, false),
      onset_s_(seats, 0.0),
      yield_until_s_(seats, -std::numeric_limits<double>::infinity()),
      states_(seats, SpeechState::Idle) {}

void SpeechStateTracker::update(double t_s, std::span<const bool> speaking) {
  const int n = seats();
  for (int k = 0; k < n; ++k) {
    const bool now = k < static_cast<int>(speaking.size()) && speaking[k];
    if (now && !speaking_[k]) {
      onset_s_[k] = t_s;
      yield_until_s_[k] = -std::numeric_limits<double>::infinity();  // speaking again
    }
    if (!now && speaking_[k] && rules_[k].turn_yielding &&
        t_s - onset_s_[k] >= rules_[k].yielding_min_utterance_s)
      yield_until_s_[k] = t_s + rules_[k].yielding_s;
    speaking_[k] = now;
  }

  for (int k = 0; k < n; ++k) {
    if (speaking_[k]) {
      const double since_onset_s = t_s - onset_s_[k];
      states_[k] = since_onset_s < rules_[k].speech_start_s ? SpeechState::SpeechStart
                   : since_onset_s < rules_[k].long_after_s ? SpeechState::SpeakingShort
                                                         : SpeechState::SpeakingLong;
      continue;
    }
    if (t_s < yield_until_s_[k]) {
      states_[k] = SpeechState::Yielding;
      continue;
    }
    bool other_holds_floor = false;
    for (int j = 0; j < n; ++j)
      if (j != k) other_holds_floor = other_holds_floor || speaking_[j] || t_s < yield_until_s_[j];
    states_[k] = other_holds_floor ? SpeechState::Listening : SpeechState::Idle;
  }
}

}  // namespace mesen::gaze
