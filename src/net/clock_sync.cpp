#include "mesen/net/clock_sync.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace mesen::net {

void ClockSync::add(const ClockExchange& e) {
  const int64_t round_trip = (e.participant_receive_us - e.participant_send_us) - (e.studio_send_us - e.studio_receive_us);
  if (round_trip < 0 || e.studio_send_us < e.studio_receive_us) return;
  const double offset = 0.5 * (double(e.studio_receive_us - e.participant_send_us) +
                               double(e.studio_send_us - e.participant_receive_us));
  points_.push_back({0.5 * double(e.participant_send_us + e.participant_receive_us), offset, round_trip});
  while (points_.size() > window_) points_.pop_front();
  fit();
}

void ClockSync::fit() {
  if (points_.size() < 4) return;
  std::vector<Point> best(points_.begin(), points_.end());
  std::sort(best.begin(), best.end(), [](const Point& a, const Point& b) { return a.round_trip_us < b.round_trip_us; });
  best_round_trip_us_ = best.front().round_trip_us;
  best.resize(std::max<size_t>(4, best.size() / 4));
  // offset = a + b (t − t_newest), least squares over the chosen points.
  reference_local_us_ = points_.back().local_us;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const Point& p : best) {
    const double x = p.local_us - reference_local_us_;
    sx += x;
    sy += p.offset_us;
    sxx += x * x;
    sxy += x * p.offset_us;
  }
  const double n = double(best.size());
  const double spread = n * sxx - sx * sx;
  // Points all at one time (or nearly): no drift to be seen yet.
  drift_ = std::abs(spread) > 1e-6 * std::max(1.0, n * sxx) ? (n * sxy - sx * sy) / spread : 0.0;
  offset_us_ = (sy - drift_ * sx) / n;
  fitted_ = true;
}

int64_t ClockSync::studio_from_local_us(int64_t local_us) const {
  if (!fitted_) return local_us;
  return local_us + int64_t(std::llround(offset_us_ + drift_ * (double(local_us) - reference_local_us_)));
}

int64_t ClockSync::local_from_studio_us(int64_t studio_us) const {
  if (!fitted_) return studio_us;
  // studio = local + offset + drift (local − ref): solved for local.
  return int64_t(std::llround((double(studio_us) - offset_us_ + drift_ * reference_local_us_) / (1.0 + drift_)));
}

}  // namespace mesen::net
