#include "participant/frame_stats.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace mesen::app {

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const size_t rank = size_t(std::ceil(q * double(values.size())));
  return values[std::min(values.size() - 1, rank == 0 ? 0 : rank - 1)];
}

void FrameStats::add(int64_t display_time_ns, int64_t period_ns, bool drawn, double cpu_ms) {
  if (last_display_ns_ > 0 && period_ns > 0 && display_time_ns > last_display_ns_) {
    // Periods between this frame's display and the last one's with no frame of ours.
    const int64_t periods = (display_time_ns - last_display_ns_ + period_ns / 2) / period_ns;
    if (periods > 1) missed_ += uint64_t(periods - 1);
  }
  ++frames_;
  if (drawn) ++drawn_;
  last_display_ns_ = display_time_ns;
  period_ns_ = period_ns;
  cpu_ms_.push_back(cpu_ms);
}

std::string FrameStats::report() const {
  std::string out = fmt::format("frames: {} drawn of {}, {} missed at {:.0f} Hz; CPU {:.2f} ms median, {:.2f} ms p99 per frame",
                                drawn_, frames_, missed_, display_hz(), quantile(cpu_ms_, 0.5), quantile(cpu_ms_, 0.99));
  if (gpu_ms_.empty()) return out + "; GPU not measured (no timestamps)";
  return out + fmt::format("; GPU {:.2f} ms median, {:.2f} ms p99 ({} frames timed)", quantile(gpu_ms_, 0.5),
                           quantile(gpu_ms_, 0.99), gpu_ms_.size());
}

}  // namespace mesen::app
