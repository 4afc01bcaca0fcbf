// One avatar's gaze update, and a 90 Hz tick of 10,000 avatars (issue 2's target: under 1 µs
// per avatar update on one core).
#include <benchmark/benchmark.h>

#include <vector>

#include "mesen/gaze/gaze_controller.hpp"

namespace {

using namespace mesen::gaze;

// Two seats facing each other 1.6 m apart; seat 1 speaks, seat 0 listens.
struct Scene {
  std::vector<SeatPoints> seats;
  GazeInputs inputs;
  Scene() {
    seats.resize(2);
    seats[0].face_world_m = {0.0, 1.45, 0.0};
    seats[0].chest_world_m = {0.0, 1.05, 0.1};
    seats[0].state = SpeechState::Listening;
    seats[1].face_world_m = {0.0, 1.45, 1.6};
    seats[1].chest_world_m = {0.0, 1.05, 1.5};
    seats[1].state = SpeechState::SpeakingLong;
    inputs.world_from_torso.position_m = {0.0, 1.0, 0.0};
    inputs.torso_eyes_m = {0.0, 0.45, 0.08};
    inputs.self_seat = 0;
    inputs.seats = seats;
    inputs.camera_world_m = glm::dvec3{2.0, 1.2, 3.0};
  }
};

void BM_GazeUpdate(benchmark::State& state, GazePreset preset) {
  Scene scene;
  GazeController controller(preset, Personality{}, 7);
  for (auto _ : state) {
    GazeOutput out = controller.update(1.0 / 90.0, scene.inputs);
    benchmark::DoNotOptimize(out);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_CAPTURE(BM_GazeUpdate, paper, preset_paper());
BENCHMARK_CAPTURE(BM_GazeUpdate, natural, preset_natural());

void BM_TenThousandAvatarsTick(benchmark::State& state, GazePreset preset) {
  constexpr int kAvatars = 10000;
  Scene scene;
  std::vector<GazeController> controllers;
  controllers.reserve(kAvatars);
  for (int i = 0; i < kAvatars; ++i) controllers.emplace_back(preset, Personality{1.0, 1.0, 0.05, 0.05, false}, mesen::random::derive_seed(1, i));
  for (auto _ : state) {
    for (GazeController& c : controllers) {
      GazeOutput out = c.update(1.0 / 90.0, scene.inputs);
      benchmark::DoNotOptimize(out);
    }
  }
  state.SetItemsProcessed(state.iterations() * kAvatars);
  // A 90 Hz tick leaves 11.1 ms; report the share of it the tick uses.
  state.counters["time_per_tick"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                                 benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK_CAPTURE(BM_TenThousandAvatarsTick, paper, preset_paper())->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TenThousandAvatarsTick, natural, preset_natural())->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
