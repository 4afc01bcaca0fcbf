#include "showlive/own_mic.hpp"

#include <algorithm>
#include <cmath>

namespace mesen::app {
namespace {
// A live mic this far behind the studio's clock (stalled, or just back) starts again at now.
constexpr int64_t kMostFramesBehind = 20;
}  // namespace

OwnMic::OwnMic(Read read, int rate_hz) : read_(std::move(read)), analyser_(rate_hz), hop_(size_t(analyser_.hop_samples())) {
  measured_.reserve(size_t(kMostFramesBehind) + 1);
}

void OwnMic::collect(double studio_now_s, net::Tracking& t) {
  t.mic_frames = 0;
  const int64_t due = int64_t(std::floor(std::max(0.0, studio_now_s) / speech::kFrameS + 1e-9));
  if (!next_ || *next_ < due - kMostFramesBehind) {
    if (next_) skipped_ += uint64_t(due - *next_);
    next_ = due;  // from now on: the past is not sent
  }
  measured_.clear();
  int64_t first = *next_;
  for (; *next_ < due; ++*next_) {
    if (!read_(*next_, hop_)) break;  // a live mic with no hop yet: the rest next time
    if (measured_.size() == size_t(kMostFramesBehind)) {
      measured_.erase(measured_.begin());
      ++first;
    }
    measured_.push_back(analyser_.push(hop_));
  }
  const size_t n = std::min(measured_.size(), size_t(net::kMaxMicFrames));
  skipped_ += measured_.size() - n;
  t.mic_frames = uint8_t(n);
  t.first_mic_frame = uint32_t(first + int64_t(measured_.size() - n));
  std::copy(measured_.end() - long(n), measured_.end(), t.mic.begin());
  sent_ += n;
}

}  // namespace mesen::app
