// Per-frame power of one channel: 20 ms windows every 10 ms, after a 100 Hz high-pass that
// keeps rumble and DC out of the speech energy.
#pragma once

#include <span>
#include <vector>

namespace mesen::speech {

class FramePower {
 public:
  explicit FramePower(int sample_rate_hz);

  int hop_samples() const { return hop_; }
  // Takes exactly hop_samples() new samples; returns the mean square of the last 20 ms.
  double push(std::span<const float> hop);

 private:
  int hop_;
  double hp_coefficient_;
  double hp_previous_in_ = 0.0;
  double hp_previous_out_ = 0.0;
  std::vector<double> window_energy_;  // energy of the last two hops
  int next_ = 0;
};

double power_to_db(double mean_square);
double db_to_power(double db);

}  // namespace mesen::speech
