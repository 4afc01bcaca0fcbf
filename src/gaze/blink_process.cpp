// Blink timing and lid profile; intervals use the same floor + gamma law as gaze episodes.
#include "mesen/gaze/blink_process.hpp"

#include "mesen/gaze/episodes.hpp"

#include <algorithm>

namespace mesen::gaze {

void BlinkProcess::schedule_next(double now_s, double rate_per_min, random::Rng& rng) {
  if (rate_per_min <= 0.0) {
    next_blink_s_ = 1e300;
    return;
  }
  const EpisodeLaw interval{law_.interval_floor_ms, law_.interval_gamma_shape};
  next_blink_s_ = now_s + draw_episode_ms(60000.0 / rate_per_min, interval, rng) / 1000.0;
}

bool BlinkProcess::update(double now_s, double rate_per_min, double shift_amplitude_deg, random::Rng& rng) {
  if (!started_) {
    started_ = true;
    // The first blink comes a residual interval from now, as if the process had always run.
    const EpisodeLaw interval{law_.interval_floor_ms, law_.interval_gamma_shape};
    next_blink_s_ = rate_per_min > 0.0
                        ? now_s + draw_residual_ms(60000.0 / rate_per_min, interval, rng) / 1000.0
                        : 1e300;
  }
  if (next_blink_s_ > 1e299 && rate_per_min > 0.0) schedule_next(now_s, rate_per_min, rng);  // rate was 0
  if (now_s - next_blink_s_ > 30.0) schedule_next(now_s, rate_per_min, rng);  // after a stall: no replay
  const double blink_length_s = (law_.closing_ms + law_.closed_ms + law_.opening_ms) / 1000.0;
  const bool blinking = now_s < blink_begin_s_ + blink_length_s;
  bool start = false;
  if (!blinking && shift_amplitude_deg > law_.evoked_threshold_deg &&
      rng.chance(law_.evoked_probability)) {
    // An evoked blink takes the place of the next spontaneous one, so the rate stays the
    // configured one and the blink moves to the shift.
    start = true;
    pending_skips_ = std::min(pending_skips_ + 1, kMaxPendingSkips);
  }
  while (now_s >= next_blink_s_) {
    if (pending_skips_ > 0) {
      --pending_skips_;
    } else if (!blinking && !start) {
      start = true;
    }
    schedule_next(next_blink_s_, rate_per_min, rng);
  }
  if (start) blink_begin_s_ = now_s;
  return start;
}

double BlinkProcess::closure(double now_s) const {
  const double t_ms = (now_s - blink_begin_s_) * 1000.0;
  if (t_ms < 0.0) return 0.0;
  if (t_ms < law_.closing_ms) return t_ms / law_.closing_ms;
  if (t_ms < law_.closing_ms + law_.closed_ms) return 1.0;
  const double opening_t_ms = t_ms - law_.closing_ms - law_.closed_ms;
  if (opening_t_ms < law_.opening_ms) return 1.0 - opening_t_ms / law_.opening_ms;
  return 0.0;
}

}  // namespace mesen::gaze
