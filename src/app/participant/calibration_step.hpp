// When the performer's calibration is taken: a menu button held 2 s on either controller, or
// `--calibrate` with a countdown from the first frame the headset is tracked; what the status line
// says meanwhile. Pure: each frame's time and the button given in.
#pragma once

#include <optional>
#include <string>

namespace mesen::app {

class CalibrationStep {
 public:
  static constexpr double hold_s = 2.0;
  // countdown_s: --calibrate's countdown, or none for the button only.
  explicit CalibrationStep(std::optional<double> countdown_s) : countdown_s_(countdown_s) {}

  // True on the one frame the calibration is to be taken.
  bool update(double now_s, bool menu_held);
  // "" when nothing is under way; "calibrating in 3 s: sit upright, look ahead, arms out" or
  // "hold menu 1.2 s more to calibrate".
  std::string prompt() const { return prompt_; }
  bool countdown_done() const { return countdown_done_; }

 private:
  std::optional<double> countdown_s_;
  std::optional<double> first_s_, held_since_s_;
  bool countdown_done_ = false;
  bool held_fired_ = false;  // this hold has calibrated; release to start another
  std::string prompt_;
};

}  // namespace mesen::app
