// Frame energies for the VAD (see frame_power.hpp).
#include "mesen/speech/frame_power.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mesen::speech {
namespace {

// Fricatives (/s/ 4–8 kHz, /ʃ/ 2.5–6 kHz, /f/ /θ/ /h/ broad and weak) above this; at low sample
// rates the corner stays under the Nyquist frequency.
constexpr double kHighBandCornerHz = 3000.0;

}  // namespace

double power_to_db(double mean_square) { return 10.0 * std::log10(mean_square + 1e-12); }
double db_to_power(double db) { return std::pow(10.0, db / 10.0); }

HighPass2::HighPass2(double corner_hz, int sample_rate_hz) {
  const double w0 = 2.0 * std::numbers::pi * corner_hz / sample_rate_hz;
  const double alpha = std::sin(w0) / std::numbers::sqrt2;  // sin(w0) / (2Q) with Q = 1/√2
  const double cos_w0 = std::cos(w0);
  const double a0 = 1.0 + alpha;
  b0_ = (1.0 + cos_w0) / 2.0 / a0;
  b1_ = -(1.0 + cos_w0) / a0;
  b2_ = b0_;
  a1_ = -2.0 * cos_w0 / a0;
  a2_ = (1.0 - alpha) / a0;
}

double HighPass2::push(double x) {
  const double y = b0_ * x + b1_ * x1_ + b2_ * x2_ - a1_ * y1_ - a2_ * y2_;
  x2_ = x1_;
  x1_ = x;
  y2_ = y1_;
  y1_ = y;
  return y;
}

FramePower::FramePower(int sample_rate_hz)
    : hop_(sample_rate_hz / 100),
      hp_coefficient_(std::exp(-2.0 * std::numbers::pi * 100.0 / sample_rate_hz)),
      window_energy_(2, 0.0),
      high_corner_hz_(std::min(kHighBandCornerHz, 0.35 * sample_rate_hz)),
      high_pass_(high_corner_hz_, sample_rate_hz),
      high_window_energy_(2, 0.0) {}

double FramePower::push(std::span<const float> hop) {
  double energy = 0.0, high_energy = 0.0;
  for (float x : hop) {
    // One-pole high-pass: y[n] = a (y[n−1] + x[n] − x[n−1]).
    const double y = hp_coefficient_ * (hp_previous_out_ + x - hp_previous_in_);
    hp_previous_in_ = x;
    hp_previous_out_ = y;
    energy += y * y;
    const double h = high_pass_.push(x);
    high_energy += h * h;
  }
  window_energy_[next_] = energy;
  high_window_energy_[next_] = high_energy;
  next_ = (next_ + 1) % 2;
  high_power_ = (high_window_energy_[0] + high_window_energy_[1]) / (2.0 * hop_);
  return (window_energy_[0] + window_energy_[1]) / (2.0 * hop_);
}

}  // namespace mesen::speech
