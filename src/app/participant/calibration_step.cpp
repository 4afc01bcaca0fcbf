#include "participant/calibration_step.hpp"

#include <cmath>

#include <fmt/format.h>

namespace mesen::app {

bool CalibrationStep::update(double now_s, bool menu_held) {
  prompt_.clear();
  if (!first_s_) first_s_ = now_s;
  if (countdown_s_ && !countdown_done_) {
    const double left_s = *first_s_ + *countdown_s_ - now_s;
    if (left_s <= 0.0) {
      countdown_done_ = true;
      return true;
    }
    prompt_ = fmt::format("calibrating in {:.0f} s: sit upright, look ahead, arms out to the sides", std::ceil(left_s));
    return false;
  }
  if (!menu_held) {
    held_since_s_.reset();
    held_fired_ = false;
    return false;
  }
  if (held_fired_) return false;
  if (!held_since_s_) held_since_s_ = now_s;
  const double left_s = *held_since_s_ + hold_s - now_s;
  if (left_s <= 1e-9) {
    held_fired_ = true;
    return true;
  }
  prompt_ = fmt::format("hold menu {:.1f} s more to calibrate (sit upright, look ahead)", left_s);
  return false;
}

}  // namespace mesen::app
