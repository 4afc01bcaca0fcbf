// Test signals with a known truth: "voices" of noise-excited syllables, mixed into mics with a
// known crosstalk gain and delay, and formant vowels of known F1, F2.
#pragma once

#include <cmath>
#include <numbers>
#include <vector>

#include "mesen/random/rng.hpp"
#include "mesen/speech/audio_clip.hpp"
#include "mesen/speech/voice_activity.hpp"

namespace mesen::speech::testing {

constexpr int kRate = 48000;

// A "voice": syllables of 120–220 ms of filtered noise with 30–80 ms gaps, inside `turns`.
inline std::vector<float> voice(const std::vector<Interval>& turns, double length_s, std::uint64_t seed,
                                double level = 0.1) {
  random::Rng rng(seed);
  std::vector<float> out(static_cast<std::size_t>(length_s * kRate), 0.0f);
  double lp = 0.0;
  for (const Interval& turn : turns) {
    double t = turn.start_s;
    while (t < turn.end_s) {
      const double syllable = std::min(rng.uniform(0.12, 0.22), turn.end_s - t);
      const auto a = static_cast<std::size_t>(t * kRate), b = static_cast<std::size_t>((t + syllable) * kRate);
      for (std::size_t i = a; i < b && i < out.size(); ++i) {
        const double phase = static_cast<double>(i - a) / static_cast<double>(b - a);
        lp = 0.7 * lp + 0.3 * rng.normal(0.0, 1.0);  // a little low-passed, like voice
        out[i] = static_cast<float>(level * 2.5 * lp * std::sin(std::numbers::pi * phase));
      }
      t += syllable + rng.uniform(0.03, 0.08);
    }
  }
  return out;
}

// Two mics: mic k = voice k × gain_k + voice j × crosstalk delayed + white noise.
inline AudioClip two_mics(const std::vector<float>& v0, const std::vector<float>& v1, double crosstalk_db,
                          double delay_ms, double noise_rms, std::uint64_t seed, double gain0_db = 0.0,
                          double gain1_db = 0.0) {
  random::Rng rng(seed);
  AudioClip clip;
  clip.sample_rate_hz = kRate;
  clip.channels = 2;
  const std::size_t n = std::min(v0.size(), v1.size());
  clip.samples.resize(2 * n);
  const double g = std::pow(10.0, crosstalk_db / 20.0);
  const auto d = static_cast<std::size_t>(delay_ms * kRate / 1000.0);
  const double m0 = std::pow(10.0, gain0_db / 20.0), m1 = std::pow(10.0, gain1_db / 20.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double leak1 = i >= d ? v1[i - d] : 0.0, leak0 = i >= d ? v0[i - d] : 0.0;
    clip.at(i, 0) = static_cast<float>(m0 * (v0[i] + g * leak1) + rng.normal(0.0, noise_rms));
    clip.at(i, 1) = static_cast<float>(m1 * (v1[i] + g * leak0) + rng.normal(0.0, noise_rms));
  }
  return clip;
}

// A vowel: a 120 Hz pulse train through two resonators at f1 and f2 (Klatt-style).
inline std::vector<float> vowel(double f1_hz, double f2_hz, double length_s, int rate = kRate) {
  std::vector<float> out(static_cast<std::size_t>(length_s * rate));
  auto resonator = [rate](double f, double bandwidth) {
    const double r = std::exp(-std::numbers::pi * bandwidth / rate);
    return std::array<double, 2>{2.0 * r * std::cos(2.0 * std::numbers::pi * f / rate), -r * r};
  };
  const auto c1 = resonator(f1_hz, 80.0), c2 = resonator(f2_hz, 100.0);
  double y1a = 0, y1b = 0, y2a = 0, y2b = 0;
  const int period = rate / 120;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double x = (i % period == 0) ? 1.0 : 0.0;
    const double y1 = x + c1[0] * y1a + c1[1] * y1b;
    y1b = y1a;
    y1a = y1;
    const double y2 = y1 + c2[0] * y2a + c2[1] * y2b;
    y2b = y2a;
    y2a = y2;
    out[i] = static_cast<float>(0.002 * y2);
  }
  return out;
}

}  // namespace mesen::speech::testing
