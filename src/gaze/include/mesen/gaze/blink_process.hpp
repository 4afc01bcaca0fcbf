// Blinks (GAZE_MODEL.md §4, §5): spontaneous blinks at conversation or rest rates, blinks
// evoked by large gaze shifts, and the lid profile of one blink.
#pragma once

#include "mesen/gaze/preset.hpp"
#include "mesen/random/rng.hpp"

namespace mesen::gaze {

class BlinkProcess {
 public:
  explicit BlinkProcess(const Blinks& law) : law_(law) {}

  // Advances to now_s. rate_per_min: the spontaneous rate for the current state.
  // shift_amplitude_deg: a gaze shift that starts now (0 if none). Returns true when a blink
  // starts. An evoked blink takes the place of the next spontaneous one (the rate stays the
  // configured one as long as evoked blinks are the fewer).
  bool update(double now_s, double rate_per_min, double shift_amplitude_deg, random::Rng& rng);

  // Lid closure of the blink in progress: 0 open … 1 closed.
  double closure(double now_s) const;

 private:
  void schedule_next(double now_s, double rate_per_min, random::Rng& rng);

  Blinks law_;
  bool started_ = false;
  double next_blink_s_ = 0.0;
  double blink_begin_s_ = -1e9;
  int pending_skips_ = 0;  // spontaneous blinks already taken by evoked ones
  static constexpr int kMaxPendingSkips = 2;
};

}  // namespace mesen::gaze
