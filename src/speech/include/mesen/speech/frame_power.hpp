// Per-frame power of one channel: 20 ms windows every 10 ms, after a 100 Hz high-pass that
// keeps rumble and DC out of the speech energy; and beside it the power of the high band alone
// (above 3 kHz), where an unvoiced fricative ("So…", "Fine…") has its energy and a room's
// low-frequency noise has little, so such an onset shows there before the vowel comes.
#pragma once

#include <span>
#include <vector>

namespace mesen::speech {

// A second-order Butterworth high-pass (RBJ's Audio EQ Cookbook biquad, Q = 1/√2).
class HighPass2 {
 public:
  HighPass2(double corner_hz, int sample_rate_hz);
  double push(double x);

 private:
  double b0_, b1_, b2_, a1_, a2_;
  double x1_ = 0.0, x2_ = 0.0, y1_ = 0.0, y2_ = 0.0;
};

class FramePower {
 public:
  explicit FramePower(int sample_rate_hz);

  int hop_samples() const { return hop_; }
  // Takes exactly hop_samples() new samples; returns the mean square of the last 20 ms.
  double push(std::span<const float> hop);
  // The same 20 ms's mean square above high_band_corner_hz(), from the last push.
  double high_band() const { return high_power_; }
  double high_band_corner_hz() const { return high_corner_hz_; }

 private:
  int hop_;
  double hp_coefficient_;
  double hp_previous_in_ = 0.0;
  double hp_previous_out_ = 0.0;
  std::vector<double> window_energy_;  // energy of the last two hops
  double high_corner_hz_;
  HighPass2 high_pass_;
  std::vector<double> high_window_energy_;
  double high_power_ = 0.0;
  int next_ = 0;
};

double power_to_db(double mean_square);
double db_to_power(double db);

}  // namespace mesen::speech
