// Real-time factor of speaker detection (frame power, noise floor, crosstalk gate, VAD and lip
// sync) for two mics at 48 kHz: seconds of audio handled per second of CPU.
#include <benchmark/benchmark.h>

#include <cmath>

#include "mesen/random/rng.hpp"
#include "mesen/speech/speaker_detector.hpp"

namespace {

using namespace mesen::speech;

// 60 s of two mics: noise with speech-like bursts in turns, 12 dB crosstalk.
AudioClip two_mics_minute() {
  mesen::random::Rng rng(5);
  AudioClip clip;
  clip.sample_rate_hz = 48000;
  clip.channels = 2;
  clip.samples.resize(2 * 48000 * 60);
  for (std::size_t i = 0; i < clip.frames(); ++i) {
    const double t = static_cast<double>(i) / 48000.0;
    const int speaker = static_cast<int>(t / 4.0) % 2;
    const double burst = std::sin(2.0 * 3.14159265 * 3.0 * t) > 0.0 ? 0.1 : 0.0;
    const double voice = burst * rng.normal(0.0, 1.0);
    clip.at(i, speaker) = static_cast<float>(voice + rng.normal(0.0, 0.01));
    clip.at(i, 1 - speaker) = static_cast<float>(0.25 * voice + rng.normal(0.0, 0.01));
  }
  return clip;
}

void BM_DetectTwoMics48k(benchmark::State& state) {
  const AudioClip clip = two_mics_minute();
  for (auto _ : state) {
    Detection d = detect(clip);
    benchmark::DoNotOptimize(d);
  }
  // Audio seconds per wall second = the real-time factor's inverse; report both.
  state.counters["audio_s_per_s"] = benchmark::Counter(clip.length_s() * static_cast<double>(state.iterations()),
                                                       benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DetectTwoMics48k)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
