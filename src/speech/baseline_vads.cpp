// Baseline detectors for comparison (see baseline_vads.hpp).
#include "mesen/speech/baseline_vads.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include <webrtc/modules/audio_processing/include/audio_processing.h>
#include <webrtc/modules/interface/module_common_types.h>

#include "mesen/speech/audio_file.hpp"
#include "mesen/speech/frame_power.hpp"
#include "mesen/speech/noise_floor.hpp"
#include "mesen/speech/speaker_detector.hpp"

namespace mesen::speech {

VoiceActivity webrtc_vad(const AudioClip& input) {
  const bool rate_ok = input.sample_rate_hz == 8000 || input.sample_rate_hz == 16000 ||
                       input.sample_rate_hz == 32000 || input.sample_rate_hz == 48000;
  const AudioClip clip = rate_ok ? input : resample(input, 16000);
  const int hop = clip.sample_rate_hz / 100;
  const std::size_t frames = clip.frames() / hop;
  std::vector<std::vector<bool>> flags(clip.channels);
  for (int k = 0; k < clip.channels; ++k) {
    std::unique_ptr<webrtc::AudioProcessing> apm(webrtc::AudioProcessing::Create());
    if (!apm || apm->voice_detection()->Enable(true) != webrtc::AudioProcessing::kNoError)
      throw std::runtime_error("webrtc-audio-processing: cannot enable its voice detection");
    webrtc::AudioFrame frame;
    for (std::size_t f = 0; f < frames; ++f) {
      frame.sample_rate_hz_ = clip.sample_rate_hz;
      frame.samples_per_channel_ = static_cast<size_t>(hop);
      frame.num_channels_ = 1;
      for (int i = 0; i < hop; ++i)
        frame.data_[i] = static_cast<int16_t>(std::lround(std::clamp(clip.at(f * hop + i, k), -1.0f, 1.0f) * 32767.0f));
      if (apm->ProcessStream(&frame) != webrtc::AudioProcessing::kNoError)
        throw std::runtime_error("webrtc-audio-processing: ProcessStream failed");
      flags[k].push_back(apm->voice_detection()->stream_has_voice());
    }
  }
  return activity_from_flags(flags, kFrameS);
}

VoiceActivity loudest_channel_wins(const AudioClip& clip, const LoudestChannelRule& rule) {
  const int n = clip.channels;
  std::vector<FramePower> power;
  std::vector<NoiseFloor> floor(n);
  for (int k = 0; k < n; ++k) power.emplace_back(clip.sample_rate_hz);
  const int hop = power[0].hop_samples();
  const std::size_t frames = clip.frames() / hop;
  const int hangover_frames = static_cast<int>(std::lround(rule.hangover_s / kFrameS));
  std::vector<std::vector<bool>> flags(n);
  std::vector<int> frames_since_win(n, 1 << 20);
  std::vector<float> samples(hop);
  std::vector<double> level_db(n), floor_db(n);
  for (std::size_t f = 0; f < frames; ++f) {
    for (int k = 0; k < n; ++k) {
      for (int i = 0; i < hop; ++i) samples[i] = clip.at(f * hop + i, k);
      const double p = power[k].push(samples);
      level_db[k] = power_to_db(p);
      floor_db[k] = power_to_db(std::max(floor[k].push(p), 1e-10));
    }
    for (int k = 0; k < n; ++k) {
      bool wins = level_db[k] - floor_db[k] >= rule.over_floor_db;
      for (int j = 0; j < n; ++j) wins = wins && (j == k || level_db[k] >= level_db[j] + rule.over_others_db);
      frames_since_win[k] = wins ? 0 : frames_since_win[k] + 1;
      flags[k].push_back(frames_since_win[k] <= hangover_frames);
    }
  }
  return activity_from_flags(flags, kFrameS);
}

}  // namespace mesen::speech
