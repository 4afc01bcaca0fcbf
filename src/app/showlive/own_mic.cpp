#include "showlive/own_mic.hpp"

#include <algorithm>
#include <cmath>

namespace mesen::app {
namespace {
// A live mic this far behind the studio's clock (stalled, or just back) starts again at now; so
// one collect never has more frames than a message takes.
constexpr int64_t kMostFramesBehind = 20;
static_assert(kMostFramesBehind <= net::kMaxMicFrames);
}  // namespace

OwnMic::OwnMic(Read read, int rate_hz) : read_(std::move(read)), analyser_(rate_hz), hop_(size_t(analyser_.hop_samples())) {}

void OwnMic::collect(double studio_now_s, net::Tracking& t) {
  const int64_t due = int64_t(std::floor(std::max(0.0, studio_now_s) / speech::kFrameS + 1e-9));
  if (!next_ || *next_ < due - kMostFramesBehind) {
    if (next_) skipped_ += uint64_t(due - *next_);
    next_ = due;  // from now on: the past is not sent
  }
  t.first_mic_frame = uint32_t(*next_);
  t.mic_frames = 0;
  for (; *next_ < due; ++*next_) {
    if (!read_(*next_, hop_)) break;  // a live mic with no hop yet: the rest next time
    t.mic[t.mic_frames++] = analyser_.push(hop_);
  }
  sent_ += t.mic_frames;
}

}  // namespace mesen::app
