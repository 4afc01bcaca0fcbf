// The performer's mic measured here for the studio's speech pipeline (the show file's seat audio
// source = "participant"): 10 ms hops read as the studio's clock passes, each measured
// (speech::MicAnalyser: the two bands' power and the vowel) and numbered by the studio's frame
// it covers; the newest go up in the next tracking message. The sound itself stays here.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "mesen/net/messages.hpp"
#include "mesen/speech/mic_frame.hpp"

namespace mesen::app {

class OwnMic {
 public:
  // One hop of the mic for the studio's frame `frame` (a file reads that frame's samples; a live
  // mic its next hop); false when it has none yet (a live mic behind, or down).
  using Read = std::function<bool(int64_t frame, std::span<float> hop)>;
  OwnMic(Read read, int rate_hz);

  // The frames due by the studio's time now_s (each frame's end at or before it), measured and put
  // into t; a mic more than 20 frames behind skips to now (those skipped are counted).
  void collect(double studio_now_s, net::Tracking& t);
  uint64_t frames_sent() const { return sent_; }
  uint64_t frames_skipped() const { return skipped_; }

 private:
  Read read_;
  speech::MicAnalyser analyser_;
  std::vector<float> hop_;
  std::optional<int64_t> next_;  // the next frame to measure; none before the first collect
  uint64_t sent_ = 0, skipped_ = 0;
};

}  // namespace mesen::app
