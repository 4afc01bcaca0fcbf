// Timing and profiles of eye and head movements (GAZE_MODEL.md §4 dynamics, §5 figures).
#pragma once

#include "mesen/gaze/preset.hpp"

namespace mesen::gaze {

// Minimum-jerk position profile (Flash & Hogan 1985): 0 at τ ≤ 0, 1 at τ ≥ 1, zero velocity
// and acceleration at both ends.
double minimum_jerk(double tau);

// Half-cosine position profile, (1 − cos πτ) / 2: its peak velocity is π/2 · A / D, which with
// the main-sequence duration lands within ±6% of the main-sequence peak velocity for 5–30°
// (minimum jerk's 1.875 · A / D would be 12–25% too fast). Used for saccades.
double half_cosine(double tau);

// Main sequence: saccade duration grows linearly with amplitude (≈ 25 ms + 2.4 ms/°).
double saccade_duration_ms(double amplitude_deg, const Dynamics& dyn);

// Peak velocity of the main sequence as REM uses it: 473 (1 − e^(−A/7.8)) °/s.
double main_sequence_peak_velocity_deg_s(double amplitude_deg);

// Peak velocity of a minimum-jerk movement of this amplitude and duration: 1.875 A / D.
double minimum_jerk_peak_velocity_deg_s(double amplitude_deg, double duration_ms);
// ... and of a half-cosine one: π/2 · A / D.
double half_cosine_peak_velocity_deg_s(double amplitude_deg, double duration_ms);

double head_duration_ms(double amplitude_deg, const Dynamics& dyn);

struct Angles2 {
  double yaw_deg = 0.0;
  double pitch_deg = 0.0;
};

inline Angles2 operator+(Angles2 a, Angles2 b) { return {a.yaw_deg + b.yaw_deg, a.pitch_deg + b.pitch_deg}; }
inline Angles2 operator-(Angles2 a, Angles2 b) { return {a.yaw_deg - b.yaw_deg, a.pitch_deg - b.pitch_deg}; }
inline Angles2 operator*(Angles2 a, double s) { return {a.yaw_deg * s, a.pitch_deg * s}; }
double magnitude_deg(Angles2 a);

// Yaw differences wrapped to (−180°, 180°], so a target passing behind is not a 360° turn.
double wrap_deg(double angle_deg);
Angles2 wrapped_difference(Angles2 to, Angles2 from);

enum class Profile { MinimumJerk, HalfCosine };

// One movement from `start` toward a goal that may keep moving (the partner moves): the
// position at time t is start + (goal − start) · profile((t − begin) / duration).
struct Movement {
  Angles2 start;
  double begin_s = 0.0;
  double duration_s = 0.0;
  Profile profile = Profile::MinimumJerk;

  Angles2 at(double t_s, Angles2 goal) const;
  bool done(double t_s) const { return t_s >= begin_s + duration_s; }
};

// Clamps eye angles (relative to the head) to the oculomotor range.
Angles2 clamp_to_eye_range(Angles2 eye, const Dynamics& dyn);

}  // namespace mesen::gaze
