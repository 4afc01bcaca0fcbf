// Per-state gaze statistics from a stream of frames (see statistics.hpp).
#include "gazesim/statistics.hpp"

#include <algorithm>
#include <cmath>

#include "mesen/gaze/episodes.hpp"

namespace mesen::app {

using gaze::SpeechState;

double StateStats::share_tolerance() const {
  return time_s > 0.0 ? 4.0 * std::sqrt(share_variance_s2) / time_s : 1.0;
}

void StateStats::add(const StateStats& o) {
  time_s += o.time_s;
  at_partner_s += o.at_partner_s;
  expected_at_partner_s += o.expected_at_partner_s;
  segments += o.segments;
  share_variance_s2 += o.share_variance_s2;
  looks += o.looks;
  look_s += o.look_s;
  censored_looks += o.censored_looks;
  averts += o.averts;
  avert_s += o.avert_s;
  shifts += o.shifts;
  shift_amplitude_deg += o.shift_amplitude_deg;
  blinks += o.blinks;
  large_shifts += o.large_shifts;
  large_shifts_with_blink += o.large_shifts_with_blink;
}

StateStats SimulationStats::state_total(SpeechState state) const {
  StateStats total;
  for (const auto& seat : per_seat) total.add(seat[static_cast<int>(state)]);
  return total;
}

double share_variance_estimate_s2(const gaze::GazePreset& preset, SpeechState state, double segment_s) {
  const gaze::StateGaze& g = preset.gaze_for(state);
  const double r = g.share_R;
  if (r <= 0.0 || r >= 1.0 || segment_s <= 0.0) return 0.0;
  const double look_s = g.mean_look_ms / 1000.0;
  const double avert_s = gaze::mean_averted_ms(r, g.mean_look_ms) / 1000.0;
  // floor + Gamma(k, θ): variance k θ² = (mean − floor)² / k.
  auto variance = [&](double mean_s) {
    const double rest_s = mean_s - gaze::effective_floor_ms(mean_s * 1000.0, preset.episodes) / 1000.0;
    return preset.episodes.gamma_shape > 0.0 ? rest_s * rest_s / preset.episodes.gamma_shape : 0.0;
  };
  const double rate = (avert_s * avert_s * variance(look_s) + look_s * look_s * variance(avert_s)) /
                      std::pow(look_s + avert_s, 3.0);
  return std::min(r * (1.0 - r) * segment_s * segment_s, rate * segment_s);
}

SeatRecorder::SeatRecorder(const gaze::GazePreset& preset, double dt_s) : preset_(&preset), dt_s_(dt_s) {}

void SeatRecorder::close_run(bool censored) {
  StateStats& s = stats_[static_cast<int>(state_)];
  const double length_s = static_cast<double>(frame_ - run_start_) * dt_s_;
  const bool complete = !censored && !run_censored_start_;
  if (at_partner_) {
    if (complete) {
      ++s.looks;
      s.look_s += length_s;
    } else {
      ++s.censored_looks;
    }
  } else if (complete) {
    ++s.averts;
    s.avert_s += length_s;
  }
}

void SeatRecorder::close_segment() {
  const double length_s = static_cast<double>(frame_ - segment_start_) * dt_s_;
  stats_[static_cast<int>(state_)].share_variance_s2 +=
      share_variance_estimate_s2(*preset_, state_, length_s);
}

void SeatRecorder::add(SpeechState state, const gaze::GazeOutput& out) {
  const bool at = out.target.at_partner();
  if (!have_previous_ || state != state_) {
    const bool was_speaking = have_previous_ && gaze::is_speaking(state_);
    if (have_previous_) {
      close_run(true);
      close_segment();
    }
    if (!was_speaking && gaze::is_speaking(state)) {
      utterance_start_ = frame_;
      utterance_began_averted_ = !at;
      utterance_was_long_ = false;
    } else if (was_speaking && !gaze::is_speaking(state) && utterance_start_ >= 0) {
      if (utterance_was_long_) {
        ++utterances_.long_utterances;
        utterances_.began_averted += utterance_began_averted_ ? 1 : 0;
        utterances_.ended_at_partner += at ? 1 : 0;
      }
      utterance_start_ = -1;
    }
    if (state == SpeechState::SpeakingLong) utterance_was_long_ = true;
    state_ = state;
    segment_start_ = frame_;
    ++stats_[static_cast<int>(state)].segments;
    run_start_ = frame_;
    run_censored_start_ = true;
    at_partner_ = at;
  } else if (at != at_partner_) {
    close_run(false);
    run_start_ = frame_;
    run_censored_start_ = false;
    at_partner_ = at;
  }
  StateStats& s = stats_[static_cast<int>(state)];
  s.time_s += dt_s_;
  if (at) s.at_partner_s += dt_s_;
  s.expected_at_partner_s += dt_s_ * preset_->gaze_for(state).share_R;
  if (out.shift_started) {
    ++s.shifts;
    s.shift_amplitude_deg += out.shift_amplitude_deg;
  }
  if (out.blink_started) ++s.blinks;
  if (out.shift_started && out.shift_amplitude_deg > 33.0) {
    ++s.large_shifts;
    // A shift made while a blink is already under way is made behind closed lids too.
    s.large_shifts_with_blink += out.blink_started || out.eyelid_closure > 0.5 ? 1 : 0;
  }
  ++frame_;
  have_previous_ = true;
}

void SeatRecorder::set_preset(const gaze::GazePreset& preset) {
  // The stretch so far belongs to the preset it was made under.
  if (have_previous_) close_segment();
  segment_start_ = frame_;
  preset_ = &preset;
}

void SeatRecorder::finish() {
  if (!have_previous_) return;
  close_run(true);
  close_segment();
  segment_start_ = frame_;
}

}  // namespace mesen::app
