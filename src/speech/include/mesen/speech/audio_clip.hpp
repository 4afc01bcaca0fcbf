// Audio in memory: interleaved float samples in [-1, 1], any channel count and rate.
#pragma once

#include <cstddef>
#include <vector>

namespace mesen::speech {

struct AudioClip {
  int sample_rate_hz = 48000;
  int channels = 1;
  std::vector<float> samples;  // interleaved: frame f, channel c at f * channels + c

  std::size_t frames() const { return channels > 0 ? samples.size() / channels : 0; }
  double length_s() const { return sample_rate_hz > 0 ? static_cast<double>(frames()) / sample_rate_hz : 0.0; }
  float at(std::size_t frame, int channel) const { return samples[frame * channels + channel]; }
  float& at(std::size_t frame, int channel) { return samples[frame * channels + channel]; }
};

// One channel of a clip as its own mono clip.
AudioClip channel_of(const AudioClip& clip, int channel);

}  // namespace mesen::speech
