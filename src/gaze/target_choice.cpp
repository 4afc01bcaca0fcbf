// Partner choice among N seats and the points looked at within an episode.
#include "mesen/gaze/target_choice.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mesen::gaze {
namespace {

bool holds_floor(SpeechState state) {
  return is_speaking(state) || state == SpeechState::Yielding;
}

bool fits_role(SpeechState self_state, SpeechState other_state) {
  if (self_state == SpeechState::Listening) return holds_floor(other_state);
  if (holds_floor(self_state)) return other_state == SpeechState::Listening;
  return true;  // idle: any other person
}

bool anyone_fits(std::span<const SeatPoints> seats, int self, SpeechState self_state) {
  for (int k = 0; k < static_cast<int>(seats.size()); ++k)
    if (k != self && seats[k].present && fits_role(self_state, seats[k].state)) return true;
  return false;
}

}  // namespace

bool is_eligible_partner(std::span<const SeatPoints> seats, int self, SpeechState self_state,
                         int other) {
  if (other < 0 || other >= static_cast<int>(seats.size()) || other == self) return false;
  if (!seats[other].present) return false;
  if (fits_role(self_state, seats[other].state)) return true;
  return !anyone_fits(seats, self, self_state);
}

int choose_partner(std::span<const SeatPoints> seats, int self, SpeechState self_state,
                   std::span<const double> last_looked_s, double now_s, random::Rng& rng) {
  const bool favour_least_recent = holds_floor(self_state);
  double total = 0.0;
  const int n = static_cast<int>(seats.size());
  auto weight = [&](int k) {
    if (!is_eligible_partner(seats, self, self_state, k)) return 0.0;
    if (!favour_least_recent) return 1.0;
    const double since_s = k < static_cast<int>(last_looked_s.size()) ? now_s - last_looked_s[k]
                                                                       : 10.0;
    return 0.5 + std::clamp(since_s, 0.0, 10.0);
  };
  for (int k = 0; k < n; ++k) total += weight(k);
  if (total <= 0.0) return -1;
  double pick = rng.uniform01() * total;
  int last_eligible = -1;
  for (int k = 0; k < n; ++k) {
    const double w = weight(k);
    if (w <= 0.0) continue;
    last_eligible = k;
    if (pick < w) return k;
    pick -= w;
  }
  return last_eligible;  // rounding at the very top of the range
}

GazeTarget choose_look(int partner, const GazePreset& preset, random::Rng& rng) {
  GazeTarget target;
  target.seat = partner;
  target.kind = rng.chance(preset.face_probability) ? TargetKind::Face : TargetKind::UpperBody;
  return target;
}

GazeTarget choose_averted(int partner, const GazePreset& preset, const Personality& who,
                          bool camera_present, random::Rng& rng) {
  GazeTarget target;
  target.seat = partner;
  if (preset.camera_awareness && who.is_host && camera_present &&
      rng.chance(preset.camera_look_probability)) {
    target.kind = TargetKind::Camera;
    return target;
  }
  target.kind = TargetKind::Averted;
  const AvertLaw& law = preset.avert;
  const double magnitude_deg = rng.uniform(law.min_deg, law.max_deg);
  // Direction around the partner: below, to one side, or above, by the law's weights, with
  // ±30° of spread inside each sector so averted points do not line up.
  const double total = law.weight_below + law.weight_side + law.weight_above;
  const double pick = rng.uniform01() * total;
  double centre_deg = 0.0;  // 0 = right (+yaw), 90 = up, 180 = left, 270 = down
  if (pick < law.weight_below) {
    centre_deg = 270.0;
  } else if (pick < law.weight_below + law.weight_side) {
    centre_deg = rng.chance(0.5) ? 0.0 : 180.0;
  } else {
    centre_deg = 90.0;
  }
  const double direction_rad =
      (centre_deg + rng.uniform(-30.0, 30.0)) * std::numbers::pi / 180.0;
  target.avert_yaw_deg = magnitude_deg * std::cos(direction_rad);
  target.avert_pitch_deg = magnitude_deg * std::sin(direction_rad);
  return target;
}

}  // namespace mesen::gaze
