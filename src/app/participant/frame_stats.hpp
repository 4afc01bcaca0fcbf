// What a participant's run did, printed at exit: frames drawn, frames missed against the display
// rate (display periods that went by with no frame of ours), CPU time per frame (median, p99) and
// the GPU time per frame the renderer's timestamp queries measured.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace mesen::app {

class FrameStats {
 public:
  FrameStats() { cpu_ms_.reserve(1 << 16); }
  // One frame: its predicted display time and period [ns], whether it was drawn, its CPU time.
  void add(int64_t display_time_ns, int64_t period_ns, bool drawn, double cpu_ms);
  void add_gpu_ms(double ms) { gpu_ms_.push_back(ms); }
  // A new session's frames follow: its clock owes nothing to the last one's.
  void new_session() { last_display_ns_ = 0; }

  uint64_t frames() const { return frames_; }
  uint64_t drawn() const { return drawn_; }
  uint64_t missed() const { return missed_; }
  double display_hz() const { return period_ns_ > 0 ? 1e9 / double(period_ns_) : 0.0; }
  // "frames: 900 drawn, 0 missed at 90 Hz; CPU 3.1 ms median, 4.0 ms p99 per frame; GPU 2.2 ms median".
  std::string report() const;

 private:
  uint64_t frames_ = 0, drawn_ = 0, missed_ = 0;
  int64_t last_display_ns_ = 0, period_ns_ = 0;
  std::vector<double> cpu_ms_, gpu_ms_;
};

// The value below which fraction q of values lie (nearest rank); 0 for none.
double quantile(std::vector<double> values, double q);

}  // namespace mesen::app
