// Runs N gaze controllers over a conversation, frame by frame on a virtual clock: the engine
// behind `mesen gaze-sim` and the statistical tests.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "gazesim/layout.hpp"
#include "gazesim/statistics.hpp"
#include "mesen/gaze/gaze_controller.hpp"
#include "mesen/gaze/preset.hpp"
#include "mesen/speech/voice_activity.hpp"

namespace mesen::app {

struct FrameRecord {
  double t_s = 0.0;
  int seat = 0;
  gaze::SpeechState state = gaze::SpeechState::Idle;
  gaze::GazeOutput gaze;
};

using FrameSink = std::function<void(const FrameRecord&)>;

struct SimulationSetup {
  gaze::GazePreset preset;
  std::vector<gaze::Personality> personalities;  // one per seat; missing seats get the last
  SeatLayout layout;
  double fps = 90.0;
  std::uint64_t seed = 1;
};

// Runs a voice-activity timeline; speech states come from SpeechStateTracker.
SimulationStats simulate_timeline(const SimulationSetup& setup,
                                  const speech::VoiceActivity& activity,
                                  const FrameSink& sink = {});

// Holds seat 0 in `state` for `length_s` (the other seats in the matching role: listening to
// it while it speaks or yields, speaking while it listens, idle while it is idle).
SimulationStats simulate_hold(const SimulationSetup& setup, gaze::SpeechState state,
                              double length_s, const FrameSink& sink = {});

// The state the other seats hold while seat 0 holds `state`.
gaze::SpeechState counterpart_state(gaze::SpeechState state);

}  // namespace mesen::app
