// Eye and head movement profiles: the main sequence for saccades, minimum jerk for shape.
#include "mesen/gaze/motion.hpp"

#include <algorithm>
#include <cmath>

namespace mesen::gaze {

double minimum_jerk(double tau) {
  if (tau <= 0.0) return 0.0;
  if (tau >= 1.0) return 1.0;
  const double t3 = tau * tau * tau;
  return t3 * (10.0 - 15.0 * tau + 6.0 * tau * tau);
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
  return start + (goal - start) * minimum_jerk(tau);
}

Angles2 clamp_to_eye_range(Angles2 eye, const Dynamics& dyn) {
  return {std::clamp(eye.yaw_deg, -dyn.eye_yaw_limit_deg, dyn.eye_yaw_limit_deg),
          std::clamp(eye.pitch_deg, -dyn.eye_pitch_down_limit_deg, dyn.eye_pitch_up_limit_deg)};
}

}  // namespace mesen::gaze
