// Eye and head movement profiles: the main sequence for saccades, minimum jerk for shape.
#include "mesen/gaze/motion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mesen::gaze {

double minimum_jerk(double tau) {
  if (tau <= 0.0) return 0.0;
  if (tau >= 1.0) return 1.0;
  const double t3 = tau * tau * tau;
  return t3 * (10.0 - 15.0 * tau + 6.0 * tau * tau);
}

double half_cosine(double tau) {
  if (tau <= 0.0) return 0.0;
  if (tau >= 1.0) return 1.0;
  return 0.5 * (1.0 - std::cos(std::numbers::pi * tau));
}

double half_cosine_peak_velocity_deg_s(double amplitude_deg, double duration_ms) {
  if (duration_ms <= 0.0) return 0.0;
  return 0.5 * std::numbers::pi * std::fabs(amplitude_deg) / (duration_ms / 1000.0);
}

double wrap_deg(double angle_deg) {
  double a = std::fmod(angle_deg + 180.0, 360.0);
  if (a < 0.0) a += 360.0;
  return a - 180.0 == -180.0 ? 180.0 : a - 180.0;
}

Angles2 wrapped_difference(Angles2 to, Angles2 from) {
  return {wrap_deg(to.yaw_deg - from.yaw_deg), to.pitch_deg - from.pitch_deg};
}

double saccade_duration_ms(double amplitude_deg, const Dynamics& dyn) {
  return dyn.saccade_base_ms + dyn.saccade_ms_per_deg * std::fabs(amplitude_deg);
}

double main_sequence_peak_velocity_deg_s(double amplitude_deg) {
  return 473.0 * (1.0 - std::exp(-std::fabs(amplitude_deg) / 7.8));
}

double minimum_jerk_peak_velocity_deg_s(double amplitude_deg, double duration_ms) {
  if (duration_ms <= 0.0) return 0.0;
  return 1.875 * std::fabs(amplitude_deg) / (duration_ms / 1000.0);
}

double head_duration_ms(double amplitude_deg, const Dynamics& dyn) {
  return dyn.head_base_ms + dyn.head_ms_per_deg * std::fabs(amplitude_deg);
}

double magnitude_deg(Angles2 a) { return std::hypot(a.yaw_deg, a.pitch_deg); }

Angles2 Movement::at(double t_s, Angles2 goal) const {
  const double tau = duration_s > 0.0 ? (t_s - begin_s) / duration_s : (t_s >= begin_s ? 1.0 : 0.0);
  const double s = profile == Profile::HalfCosine ? half_cosine(tau) : minimum_jerk(tau);
  return start + wrapped_difference(goal, start) * s;
}

Angles2 clamp_to_eye_range(Angles2 eye, const Dynamics& dyn) {
  return {std::clamp(eye.yaw_deg, -dyn.eye_yaw_limit_deg, dyn.eye_yaw_limit_deg),
          std::clamp(eye.pitch_deg, -dyn.eye_pitch_down_limit_deg, dyn.eye_pitch_up_limit_deg)};
}

}  // namespace mesen::gaze
