// Pacing a recording into 10 ms hops (see file_source.hpp).
#include "mesen/speech/file_source.hpp"

#include <algorithm>
#include <cmath>

#include "mesen/speech/audio_file.hpp"

namespace mesen::speech {

FileSource::FileSource(const AudioClip& clip, int sample_rate_hz)
    : clip_(clip.sample_rate_hz == sample_rate_hz ? clip : resample(clip, sample_rate_hz)),
      hop_(sample_rate_hz / 100) {}

long FileSource::hops_due(double now_s) const {
  const long total = static_cast<long>(clip_.frames() / hop_);
  const long due = std::min(total, static_cast<long>(std::floor(now_s / 0.010 + 1e-9)));
  return std::max(0L, due - next_hop_);
}

bool FileSource::next(std::vector<std::vector<float>>& hops) {
  if (finished()) return false;
  hops.resize(clip_.channels);
  const std::size_t first = static_cast<std::size_t>(next_hop_) * hop_;
  for (int k = 0; k < clip_.channels; ++k) {
    hops[k].resize(hop_);
    for (int i = 0; i < hop_; ++i) hops[k][i] = clip_.at(first + i, k);
  }
  ++next_hop_;
  return true;
}

}  // namespace mesen::speech
