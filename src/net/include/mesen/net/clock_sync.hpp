// A participant's estimate of the studio's clock (issue 13, "Clock sync"): NTP-style exchanges
// (the participant's send time t0, the studio's receive and send times t1 and t2, the
// participant's receive time t3) give each an offset ((t1 − t0) + (t2 − t3)) / 2 and a round trip
// (t3 − t0) − (t2 − t1); of the last exchanges, the quarter with the shortest round trips (the least
// queueing, so the least asymmetry) are fitted with a line, offset and drift, by least squares.
// Pure: times given in, microseconds.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>

namespace mesen::net {

struct ClockExchange {
  int64_t participant_send_us = 0, studio_receive_us = 0, studio_send_us = 0, participant_receive_us = 0;
};

class ClockSync {
 public:
  explicit ClockSync(size_t window = 64) : window_(window) {}

  // Exchanges whose round trip is negative (clocks read out of order) are dropped.
  void add(const ClockExchange& e);
  // At least four exchanges: an offset to trust.
  bool ready() const { return fitted_; }
  // The studio's time at a participant's time (the participant's own until ready).
  int64_t studio_from_local_us(int64_t local_us) const;
  int64_t local_from_studio_us(int64_t studio_us) const;
  double offset_us() const { return offset_us_; }  // studio − participant at the newest exchange
  double drift_ppm() const { return drift_ * 1e6; }
  int64_t best_round_trip_us() const { return best_round_trip_us_; }

 private:
  struct Point {
    double local_us, offset_us;
    int64_t round_trip_us;
  };
  void fit();

  size_t window_;
  std::deque<Point> points_;
  bool fitted_ = false;
  double reference_local_us_ = 0.0, offset_us_ = 0.0, drift_ = 0.0;
  int64_t best_round_trip_us_ = 0;
};

}  // namespace mesen::net
