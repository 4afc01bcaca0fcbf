// Frame energies for the VAD (see frame_power.hpp).
#include "mesen/speech/frame_power.hpp"

#include <cmath>
#include <numbers>

namespace mesen::speech {

double power_to_db(double mean_square) { return 10.0 * std::log10(mean_square + 1e-12); }
double db_to_power(double db) { return std::pow(10.0, db / 10.0); }

FramePower::FramePower(int sample_rate_hz)
    : hop_(sample_rate_hz / 100),
      hp_coefficient_(std::exp(-2.0 * std::numbers::pi * 100.0 / sample_rate_hz)),
      window_energy_(2, 0.0) {}

double FramePower::push(std::span<const float> hop) {
  double energy = 0.0;
  for (float x : hop) {
    // One-pole high-pass: y[n] = a (y[n−1] + x[n] − x[n−1]).
    const double y = hp_coefficient_ * (hp_previous_out_ + x - hp_previous_in_);
    hp_previous_in_ = x;
    hp_previous_out_ = y;
    energy += y * y;
  }
  window_energy_[next_] = energy;
  next_ = (next_ + 1) % 2;
  return (window_energy_[0] + window_energy_[1]) / (2.0 * hop_);
}

}  // namespace mesen::speech
