// A recording played as if it were live mics: 10 ms hops per seat, paced by whatever clock the
// caller reads (a real steady clock for real time, a virtual one for a deterministic show).
// The clip is resampled to the show's rate once, up front.
#pragma once

#include <span>
#include <vector>

#include "mesen/speech/audio_clip.hpp"

namespace mesen::speech {

class FileSource {
 public:
  // clip: channel k = seat k's mic. sample_rate_hz: the rate the detector runs at.
  FileSource(const AudioClip& clip, int sample_rate_hz);

  int seats() const { return clip_.channels; }
  int hop_samples() const { return hop_; }
  // Hops whose end lies at or before now_s (seconds since the start) and were not yet taken.
  long hops_due(double now_s) const;
  // The next hop of every seat (zeros past the end); advances by one hop. False at the end.
  bool next(std::vector<std::vector<float>>& hops);
  bool finished() const { return static_cast<std::size_t>(next_hop_ + 1) * hop_ > clip_.frames(); }
  double position_s() const { return static_cast<double>(next_hop_) * 0.010; }

 private:
  AudioClip clip_;
  int hop_;
  long next_hop_ = 0;
};

}  // namespace mesen::speech
