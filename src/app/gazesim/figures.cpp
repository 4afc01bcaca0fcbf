// Collects what the figures need while a simulation runs, then lays out the panels.
#include "gazesim/figures.hpp"

#include <algorithm>
#include <cmath>

#include "mesen/gaze/head_eye_split.hpp"

namespace mesen::app {
namespace {

using gaze::SpeechState;

Rgb state_color(SpeechState s) {
  switch (s) {
    case SpeechState::SpeechStart: return {1.0, 0.55, 0.1};
    case SpeechState::SpeakingShort: return {1.0, 0.75, 0.3};
    case SpeechState::SpeakingLong: return {0.95, 0.85, 0.45};
    case SpeechState::Listening: return {0.55, 0.75, 1.0};
    case SpeechState::Idle: return {0.85, 0.85, 0.85};
    case SpeechState::Yielding: return {0.8, 0.6, 1.0};
  }
  return {1, 1, 1};
}

constexpr Rgb kTarget{0.55, 0.55, 0.55}, kHead{0.1, 0.3, 0.85}, kEye{0.1, 0.65, 0.3}, kGaze{0.85, 0.1, 0.1};

}  // namespace

FigureRecorder::FigureRecorder(double window_s, gaze::Personality personality)
    : window_s_(window_s), personality_(personality) {}

void FigureRecorder::begin_preset(const std::string& preset) {
  timelines_.push_back({});
  timelines_.back().preset = preset;
}

void FigureRecorder::add(const FrameRecord& f) {
  if (timelines_.empty()) begin_preset("");
  Timeline& tl = timelines_.back();
  const gaze::GazeOutput& g = f.gaze;
  if (f.seat != 0) return;
  if (g.shift_started) tl.last_shift_s = f.t_s;
  if (f.t_s < window_s_) {
    tl.t.push_back(f.t_s);
    tl.target.push_back(g.target_yaw_deg);
    tl.head.push_back(g.head_yaw_deg);
    tl.eye.push_back(g.left_eye.yaw_deg);
    tl.gaze.push_back(g.head_yaw_deg + 0.5 * (g.left_eye.yaw_deg + g.right_eye.yaw_deg));
    const Rgb color = state_color(f.state);
    if (tl.bands.empty() || tl.bands.back().color.r != color.r || tl.bands.back().color.g != color.g)
      tl.bands.push_back({f.t_s, f.t_s, color});
    tl.bands.back().x1 = f.t_s;
  }
  // Settled frames (1 s after a shift, one in nine) show where the model rests.
  if (f.t_s - tl.last_shift_s >= 1.0 && frames_seen_++ % 9 == 0 && settled_abs_yaw_.size() < 20000) {
    settled_abs_yaw_.push_back(std::fabs(g.target_yaw_deg));
    settled_head_yaw_.push_back(std::fabs(g.head_yaw_deg));
    settled_eye_yaw_.push_back(std::fabs(0.5 * (g.left_eye.yaw_deg + g.right_eye.yaw_deg)));
    settled_abs_pitch_.push_back(std::fabs(g.target_pitch_deg));
    settled_head_pitch_.push_back(std::fabs(g.head_pitch_deg));
    settled_eye_pitch_.push_back(std::fabs(0.5 * (g.left_eye.pitch_deg + g.right_eye.pitch_deg)));
  }
}

std::vector<Panel> FigureRecorder::panels() const {
  std::vector<Panel> panels;
  for (const Timeline& tl : timelines_) {
    Panel p;
    p.title = "preset " + tl.preset + ": seat 0 yaw over time";
    p.x_label = "time [s]";
    p.y_label = "yaw relative to torso [deg]";
    p.x_min = 0.0;
    p.x_max = window_s_;
    // Round the data's range out to tens of degrees.
    double low = -10.0, high = 30.0;
    for (const auto* v : {&tl.target, &tl.head, &tl.eye, &tl.gaze})
      for (double y : *v) {
        low = std::min(low, y);
        high = std::max(high, y);
      }
    p.y_min = 10.0 * std::floor(low / 10.0);
    p.y_max = 10.0 * std::ceil(high / 10.0);
    p.bands = tl.bands;
    p.series = {{"target V_x", kTarget, tl.t, tl.target, false, 1.2},
                {"head H_x", kHead, tl.t, tl.head, false, 2.0},
                {"eye E_x (left)", kEye, tl.t, tl.eye, false, 1.6},
                {"gaze head+eye", kGaze, tl.t, tl.gaze, false, 1.2}};
    for (SpeechState s : {SpeechState::SpeechStart, SpeechState::SpeakingShort, SpeechState::SpeakingLong,
                          SpeechState::Listening, SpeechState::Idle, SpeechState::Yielding})
      p.band_legend.push_back({std::string(gaze::speech_state_name(s)), state_color(s)});
    panels.push_back(std::move(p));
  }

  const double a = personality_.alpha, b = personality_.beta;
  auto split_panel = [&](bool yaw) {
    Panel p;
    p.title = yaw ? "head-eye split, horizontal (paper 3.1)" : "head-eye split, vertical (paper 3.1)";
    p.x_label = yaw ? "|V_x| [deg]" : "|V_y| [deg]";
    p.y_label = "angle [deg]";
    p.x_max = yaw ? 150.0 : 45.0;
    p.y_max = yaw ? 80.0 : 45.0;
    Series eye{"eyes E (formula)", kEye, {}, {}}, head{"head H (formula)", kHead, {}, {}};
    for (double v = 0.0; v <= p.x_max + 1e-9; v += 0.05) {
      const gaze::HeadEyeSplit s = yaw ? gaze::split_gaze(v, 0.0, a, b) : gaze::split_gaze(0.0, v, a, b);
      eye.x.push_back(v);
      head.x.push_back(v);
      eye.y.push_back(yaw ? s.eye_yaw_deg : s.eye_pitch_deg);
      head.y.push_back(yaw ? s.head_yaw_deg : s.head_pitch_deg);
    }
    Series head_seen{"head, simulated (settled)", {0.4, 0.55, 1.0}, yaw ? settled_abs_yaw_ : settled_abs_pitch_,
                     yaw ? settled_head_yaw_ : settled_head_pitch_, true};
    Series eye_seen{"eyes, simulated (settled)", {0.45, 0.85, 0.5}, yaw ? settled_abs_yaw_ : settled_abs_pitch_,
                    yaw ? settled_eye_yaw_ : settled_eye_pitch_, true};
    p.series = {head_seen, eye_seen, eye, head};
    return p;
  };
  panels.push_back(split_panel(true));
  panels.push_back(split_panel(false));
  return panels;
}

}  // namespace mesen::app
