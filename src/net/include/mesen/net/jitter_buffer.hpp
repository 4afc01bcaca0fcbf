// Playing another seat's samples smoothly although they arrive unevenly (issue 13): samples carry
// the sender's time; they are played a delay behind the newest sender time known, the delay
// starting at two sample intervals and growing with the measured jitter (RFC 3550's estimator:
// the change of transit time between consecutive samples, smoothed by 1/16), at most 100 ms.
// Between samples the two around the play time are interpolated; past the newest, extrapolated for
// at most extrapolate_s, then held. Pure: times given in (seconds, the sender's clock).
#pragma once

#include <algorithm>
#include <cmath>
#include <deque>
#include <functional>
#include <optional>

namespace mesen::net {

enum class Playout { empty, interpolated, extrapolated, held };

template <typename T>
class JitterBuffer {
 public:
  // blend(a, b, u): a at u = 0, b at u = 1 (u > 1 extrapolates).
  using Blend = std::function<T(const T&, const T&, double)>;
  struct Limits {
    double max_delay_s = 0.1;
    double extrapolate_s = 0.05;
    size_t capacity = 64;
  };

  explicit JitterBuffer(Blend blend, Limits limits = {}) : blend_(std::move(blend)), limits_(limits) {}

  // A sample sent at sent_s (the sender's clock) that arrived at arrived_s (the receiver's clock
  // mapped to the sender's). Late ones (older than the newest) are dropped and counted.
  void push(double sent_s, double arrived_s, const T& value) {
    if (!samples_.empty() && sent_s <= samples_.back().sent_s) {
      ++late_;
      return;
    }
    if (!samples_.empty()) {
      const double interval = sent_s - samples_.back().sent_s;
      interval_s_ = interval_s_ > 0.0 ? interval_s_ + (interval - interval_s_) / 16.0 : interval;
      const double transit = arrived_s - sent_s;
      jitter_s_ += (std::abs(transit - last_transit_s_) - jitter_s_) / 16.0;
      last_transit_s_ = transit;
    } else {
      last_transit_s_ = arrived_s - sent_s;
    }
    samples_.push_back({sent_s, value});
    while (samples_.size() > limits_.capacity) samples_.pop_front();
  }

  // How far behind the newest sample the buffer plays now.
  double delay_s() const {
    return std::min(limits_.max_delay_s, std::max(2.0 * interval_s_, interval_s_ + 3.0 * jitter_s_));
  }

  // The value to show at now_s (sender's clock): the samples around now − delay blended, or the
  // newest carried on or held.
  Playout sample(double now_s, T& out) {
    if (samples_.empty()) return Playout::empty;
    const double play_s = now_s - delay_s();
    while (samples_.size() > 2 && samples_[1].sent_s <= play_s) samples_.pop_front();  // keep one before
    const Entry& a = samples_.front();
    if (play_s <= a.sent_s) {  // not yet at the oldest kept: it is what there is
      out = a.value;
      return Playout::interpolated;
    }
    if (samples_.size() == 1) {  // one sample and time past it: nothing to carry it on by
      out = a.value;
      return Playout::held;
    }
    const Entry& b = samples_[1];
    const double step_s = b.sent_s - a.sent_s;
    if (play_s <= b.sent_s) {
      out = blend_(a.value, b.value, (play_s - a.sent_s) / step_s);
      return Playout::interpolated;
    }
    // Past the newest (a gap): carried on along the last step for a while, then held there.
    const double beyond_s = play_s - b.sent_s;
    out = blend_(a.value, b.value, 1.0 + std::min(beyond_s, limits_.extrapolate_s) / step_s);
    return beyond_s <= limits_.extrapolate_s ? Playout::extrapolated : Playout::held;
  }

  unsigned long late() const { return late_; }
  double jitter_s() const { return jitter_s_; }

 private:
  struct Entry {
    double sent_s;
    T value;
  };
  Blend blend_;
  Limits limits_;
  std::deque<Entry> samples_;
  double interval_s_ = 0.0, jitter_s_ = 0.0, last_transit_s_ = 0.0;
  unsigned long late_ = 0;
};

}  // namespace mesen::net
