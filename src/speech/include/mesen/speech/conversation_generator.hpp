// A generated turn-taking conversation (who speaks when), for the gaze simulator, the demo and
// the labelled test audio: turns with pauses, overlapping turn starts, backchannels, and a
// share of long (≥ 5 s) turns. Seeded and deterministic.
#pragma once

#include <cstdint>

#include "mesen/speech/voice_activity.hpp"

namespace mesen::speech {

struct ConversationShape {
  int seats = 2;
  double length_s = 600.0;
  std::uint64_t seed = 1;
  double long_turn_share = 0.5;  // turns of 5–20 s; the rest are 1–5 s
  double pause_min_s = 0.2;      // gap between turns
  double pause_max_s = 1.0;
  double overlap_share = 0.15;   // turns that start before the previous one ends
  double overlap_min_s = 0.2;
  double overlap_max_s = 1.0;
  double backchannels_per_min = 6.0;  // short listener responses ("mm", "yeah")
  double backchannel_min_s = 0.2;
  double backchannel_max_s = 0.6;
};

VoiceActivity generate_conversation(const ConversationShape& shape);

}  // namespace mesen::speech
