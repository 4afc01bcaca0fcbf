// The frame loop of gaze-sim: speech states → controllers → statistics (and a frame sink).
#include "gazesim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "mesen/random/rng.hpp"
#include "mesen/gaze/speech_states.hpp"

namespace mesen::app {
namespace {

using gaze::SpeechState;

struct Cast {
  std::vector<gaze::GazeController> controllers;
  std::vector<SeatRecorder> recorders;
  std::vector<gaze::SeatPoints> points;
};

Cast make_cast(const SimulationSetup& setup, double dt_s, std::uint64_t seed) {
  Cast cast;
  const int n = setup.layout.seats();
  for (int k = 0; k < n; ++k) {
    gaze::Personality who = setup.personalities.empty()
                                ? gaze::Personality{}
                                : setup.personalities[std::min<std::size_t>(k, setup.personalities.size() - 1)];
    cast.controllers.emplace_back(setup.preset, who, random::derive_seed(seed, 100 + k));
    cast.recorders.emplace_back(setup.preset, dt_s);
    gaze::SeatPoints p;
    p.face_world_m = world_point(setup.layout.world_from_torso[k], setup.layout.torso_eyes_m);
    p.chest_world_m = world_point(setup.layout.world_from_torso[k], setup.layout.torso_chest_m);
    cast.points.push_back(p);
  }
  return cast;
}

// One frame for every seat, with the states already set in cast.points.
void step(const SimulationSetup& setup, Cast& cast, double t_s, double dt_s, const FrameSink& sink) {
  const int n = setup.layout.seats();
  for (int k = 0; k < n; ++k) {
    gaze::GazeInputs in;
    in.world_from_torso = setup.layout.world_from_torso[k];
    in.torso_eyes_m = setup.layout.torso_eyes_m;
    in.self_seat = k;
    in.seats = cast.points;
    in.camera_world_m = setup.layout.camera_world_m;
    const gaze::GazeOutput out = cast.controllers[k].update(dt_s, in);
    cast.recorders[k].add(cast.points[k].state, out);
    if (sink) sink({t_s, k, cast.points[k].state, out});
  }
}

SimulationStats collect(Cast& cast, double length_s) {
  SimulationStats stats;
  stats.length_s = length_s;
  for (auto& recorder : cast.recorders) {
    recorder.finish();
    stats.per_seat.push_back(recorder.stats());
    stats.utterances.long_utterances += recorder.utterances().long_utterances;
    stats.utterances.began_averted += recorder.utterances().began_averted;
    stats.utterances.ended_at_partner += recorder.utterances().ended_at_partner;
  }
  return stats;
}

long frame_count(double length_s, double fps) {
  return static_cast<long>(std::floor(std::max(length_s, 0.0) * fps + 1e-9));
}

}  // namespace

SimulationStats simulate_timeline(const SimulationSetup& setup, const speech::VoiceActivity& activity,
                                  const FrameSink& sink) {
  const double dt_s = 1.0 / setup.fps;
  Cast cast = make_cast(setup, dt_s, setup.seed);
  const int n = setup.layout.seats();
  gaze::SpeechStateRules rules;
  rules.turn_yielding = setup.preset.turn_yielding;
  rules.yielding_s = setup.preset.yielding_s;
  rules.yielding_min_utterance_s = setup.preset.yielding_min_utterance_s;
  gaze::SpeechStateTracker tracker(n, rules);
  speech::ActivityCursor cursor(activity);
  // A bool array, since SpeechStateTracker takes span<const bool> (vector<bool> has none).
  const auto speaking = std::make_unique<bool[]>(n);
  const long frames = frame_count(activity.length_s, setup.fps);
  for (long f = 0; f < frames; ++f) {
    const double t_s = static_cast<double>(f) * dt_s;
    for (int k = 0; k < n; ++k) speaking[k] = cursor.speaking(k, t_s);
    tracker.update(t_s, std::span<const bool>(speaking.get(), n));
    for (int k = 0; k < n; ++k) cast.points[k].state = tracker.state(k);
    step(setup, cast, t_s, dt_s, sink);
  }
  return collect(cast, static_cast<double>(frames) * dt_s);
}

SpeechState counterpart_state(SpeechState state) {
  switch (state) {
    case SpeechState::Listening: return SpeechState::SpeakingLong;
    case SpeechState::Idle: return SpeechState::Idle;
    default: return SpeechState::Listening;  // seat 0 speaks or yields
  }
}

SimulationStats simulate_hold(const SimulationSetup& setup, SpeechState state, double length_s,
                              const FrameSink& sink) {
  const double dt_s = 1.0 / setup.fps;
  // Each held state gets its own random stream, so the rows of a --hold table are independent.
  Cast cast = make_cast(setup, dt_s, random::derive_seed(setup.seed, 1000 + static_cast<int>(state)));
  for (int k = 0; k < setup.layout.seats(); ++k)
    cast.points[k].state = k == 0 ? state : counterpart_state(state);
  const long frames = frame_count(length_s, setup.fps);
  for (long f = 0; f < frames; ++f) step(setup, cast, static_cast<double>(f) * dt_s, dt_s, sink);
  return collect(cast, static_cast<double>(frames) * dt_s);
}

}  // namespace mesen::app
