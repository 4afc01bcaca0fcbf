// Pins the dynamics of preset natural (GAZE_MODEL.md §4, §5): saccades on the main sequence,
// the head's latency, and the vestibulo-ocular reflex holding the gaze while the head turns.
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "mesen/gaze/gaze_controller.hpp"
#include "mesen/gaze/head_eye_split.hpp"
#include "mesen/gaze/preset.hpp"
#include "scene.hpp"

namespace mesen::gaze {
namespace {

using namespace mesen::gaze::testing;
using S = SpeechState;
constexpr double kDt = 1.0 / 90.0;

// §5: saccade ≈ 25 ms + 2.4 ms/°; the head starts 50 ms after the eyes and takes
// 200 ms + 4 ms/° (preset.hpp's Dynamics, checked against the preset below).
double saccade_ms(double amplitude_deg) { return 25.0 + 2.4 * amplitude_deg; }

GazePreset natural_cyclopean(bool vor) {
  GazePreset p = preset_natural();
  p.vergence = false;  // gaze = head + eye
  p.blinks = false;    // blinks draw from the same stream; keep vor on/off runs in step
  p.dyn.vor = vor;
  return p;
}

// One gaze shift as the outputs show it.
struct Shift {
  std::size_t frame;       // the frame the new target was taken
  std::size_t next_frame;  // the next shift (or the end)
  Angles2 from;            // gaze, head and eye just before
  Angles2 head_from;
  Angles2 eye_from;
  Angles2 goal;            // gaze, head and eye goals of split_gaze (α = β = 1)
  Angles2 head_goal;
  Angles2 eye_goal;
  double amplitude_deg;
};

std::vector<Shift> shifts_of(const std::vector<Frame>& frames) {
  std::vector<Shift> out;
  for (std::size_t i = 1; i < frames.size(); ++i) {
    const GazeOutput& o = frames[i].out;
    if (!o.shift_started) continue;
    const GazeOutput& p = frames[i - 1].out;
    const HeadEyeSplit e = split_gaze(o.target_yaw_deg, o.target_pitch_deg, 1.0, 1.0);
    Shift s;
    s.frame = i;
    s.from = {gaze_yaw(p), gaze_pitch(p)};
    s.head_from = {p.head_yaw_deg, p.head_pitch_deg};
    s.eye_from = {p.left_eye.yaw_deg, p.left_eye.pitch_deg};
    s.head_goal = {e.head_yaw_deg, e.head_pitch_deg};
    s.eye_goal = {e.eye_yaw_deg, e.eye_pitch_deg};
    s.goal = s.head_goal + s.eye_goal;
    s.amplitude_deg = magnitude_deg(s.goal - s.from);
    if (!out.empty()) out.back().next_frame = i;
    out.push_back(s);
  }
  if (!out.empty()) out.back().next_frame = frames.size();
  return out;
}

double error_deg(const GazeOutput& o, Angles2 goal) {
  return magnitude_deg(Angles2{gaze_yaw(o), gaze_pitch(o)} - goal);
}

// No frame of the shift has the eye at its oculomotor limit (GAZE_MODEL.md §4 limits clamp the
// eye there, and the gaze then waits for the head: not what these tests are about).
bool unclamped(const std::vector<Frame>& frames, const Shift& s) {
  const Dynamics dyn = preset_natural().dyn;
  for (std::size_t k = s.frame; k < s.next_frame; ++k) {
    const EyeAngles& e = frames[k].out.left_eye;
    if (std::fabs(e.yaw_deg) > dyn.eye_yaw_limit_deg - 1e-6) return false;
    if (e.pitch_deg > dyn.eye_pitch_up_limit_deg - 1e-6) return false;
    if (e.pitch_deg < -dyn.eye_pitch_down_limit_deg + 1e-6) return false;
  }
  return true;
}

double seconds(const std::vector<Frame>& frames, const Shift& s, std::size_t k) {
  return frames[k].t_s - frames[s.frame].t_s;
}

TEST(GazeDynamics, PresetNaturalUsesTheMainSequenceFigures) {
  const Dynamics& dyn = preset_natural().dyn;
  EXPECT_DOUBLE_EQ(dyn.saccade_base_ms, 25.0);
  EXPECT_DOUBLE_EQ(dyn.saccade_ms_per_deg, 2.4);
  EXPECT_DOUBLE_EQ(dyn.head_latency_ms, 50.0);
  EXPECT_TRUE(preset_natural().dynamics);
  EXPECT_FALSE(preset_paper().dynamics);
}

TEST(GazeDynamics, SaccadeLandsAtTheMainSequenceDurationAndNotMuchEarlier) {
  GazeController c(natural_cyclopean(true), Personality{}, 21);
  Scene s = two_facing();
  set_states(s, {S::Listening, S::SpeakingLong});
  const std::vector<Frame> frames = record(c, s, 90 * 300, kDt);
  int checked = 0;
  for (const Shift& sh : shifts_of(frames)) {
    ASSERT_NEAR(frames[sh.frame].out.shift_amplitude_deg, sh.amplitude_deg, 1e-9);
    const double d_s = saccade_ms(sh.amplitude_deg) / 1000.0;
    if (sh.amplitude_deg < 5.0 || !unclamped(frames, sh)) continue;
    if (seconds(frames, sh, sh.next_frame - 1) < d_s + 2 * kDt) continue;
    for (std::size_t k = sh.frame; k < sh.next_frame; ++k) {
      const double t = seconds(frames, sh, k);
      const double err = error_deg(frames[k].out, sh.goal);
      if (t < 0.6 * d_s) {
        // Minimum jerk or not, a main-sequence saccade is not 90% done at 60% of its time.
        ASSERT_GT(err, 0.1 * sh.amplitude_deg) << "t = " << t << " of " << d_s;
      } else if (t >= d_s + 1e-6) {
        ASSERT_LT(err, 1e-6) << "t = " << t << " of " << d_s;  // landed (within one frame)
      }
    }
    ++checked;
  }
  EXPECT_GT(checked, 50);
}

TEST(GazeDynamics, TheHeadStartsAfterItsLatencyAndArrivesOnTime) {
  GazeController c(natural_cyclopean(true), Personality{}, 22);
  Scene s = three_around();
  set_states(s, {S::Idle, S::Idle, S::Idle});
  const std::vector<Frame> frames = record(c, s, 90 * 300, kDt);
  const Dynamics dyn = preset_natural().dyn;
  int checked = 0;
  for (const Shift& sh : shifts_of(frames)) {
    const double head_amplitude = magnitude_deg(sh.head_goal - sh.head_from);
    if (head_amplitude < 2.0) continue;
    const double end_s = (dyn.head_latency_ms + dyn.head_base_ms + dyn.head_ms_per_deg * head_amplitude) / 1000.0;
    if (seconds(frames, sh, sh.next_frame - 1) < end_s + 2 * kDt) continue;
    for (std::size_t k = sh.frame; k < sh.next_frame; ++k) {
      const double t = seconds(frames, sh, k);
      const GazeOutput& o = frames[k].out;
      const Angles2 head{o.head_yaw_deg, o.head_pitch_deg};
      if (t < dyn.head_latency_ms / 1000.0 - 1e-6) {
        ASSERT_LT(magnitude_deg(head - sh.head_from), 1e-9) << t;
      } else if (t >= end_s + 1e-6) {
        ASSERT_LT(magnitude_deg(head - sh.head_goal), 1e-9) << t;
      }
    }
    ++checked;
  }
  EXPECT_GT(checked, 20);
}

// Shifts of about 40° that move the head by 10° or more and leave time for it to arrive.
std::vector<Shift> large_head_shifts(const std::vector<Frame>& frames) {
  const Dynamics dyn = preset_natural().dyn;
  std::vector<Shift> out;
  for (const Shift& sh : shifts_of(frames)) {
    const double head_amplitude = magnitude_deg(sh.head_goal - sh.head_from);
    if (sh.amplitude_deg < 30.0 || sh.amplitude_deg > 50.0 || head_amplitude < 10.0) continue;
    if (!unclamped(frames, sh)) continue;
    const double end_s = (dyn.head_latency_ms + head_duration_ms(head_amplitude, dyn)) / 1000.0;
    if (seconds(frames, sh, sh.next_frame - 1) < end_s) continue;
    out.push_back(sh);
  }
  return out;
}

// Frames after the saccade has landed while the head still turns (and is 20 ms from arriving).
template <typename F>
void during_head_motion(const std::vector<Frame>& frames, const Shift& sh, F&& f) {
  const Dynamics dyn = preset_natural().dyn;
  const double head_amplitude = magnitude_deg(sh.head_goal - sh.head_from);
  const double landed_s = saccade_ms(sh.amplitude_deg) / 1000.0 + 1e-6;
  const double head_end_s = (dyn.head_latency_ms + head_duration_ms(head_amplitude, dyn)) / 1000.0;
  for (std::size_t k = sh.frame; k < sh.next_frame; ++k) {
    const double t = seconds(frames, sh, k);
    if (t < landed_s || t >= head_end_s - 0.02) continue;
    f(frames[k].out);
  }
}

TEST(GazeDynamics, VorHoldsTheGazeOnTargetWhileTheHeadStillTurns) {
  GazeController c(natural_cyclopean(true), Personality{}, 23);
  Scene s = three_around();
  set_states(s, {S::Idle, S::Idle, S::Idle});
  const std::vector<Frame> frames = record(c, s, 90 * 600, kDt);
  const std::vector<Shift> shifts = large_head_shifts(frames);
  ASSERT_GE(shifts.size(), 5u);
  for (const Shift& sh : shifts) {
    int n = 0;
    during_head_motion(frames, sh, [&](const GazeOutput& o) {
      ++n;
      EXPECT_LT(error_deg(o, sh.goal), 1.0);
      EXPECT_GT(magnitude_deg(Angles2{o.head_yaw_deg, o.head_pitch_deg} - sh.head_goal), 1e-6);
    });
    EXPECT_GT(n, 3);
  }
}

TEST(GazeDynamics, WithoutVorTheGazeDriftsWhileTheHeadTurns) {
  GazeController with(natural_cyclopean(true), Personality{}, 23);
  GazeController without(natural_cyclopean(false), Personality{}, 23);
  Scene s = three_around();
  set_states(s, {S::Idle, S::Idle, S::Idle});
  const std::vector<Frame> a = record(with, s, 90 * 600, kDt);
  const std::vector<Frame> b = record(without, s, 90 * 600, kDt);
  for (std::size_t k = 0; k < a.size(); ++k) ASSERT_EQ(a[k].out.target, b[k].out.target) << k;
  const std::vector<Shift> shifts = large_head_shifts(b);
  ASSERT_GE(shifts.size(), 5u);
  for (const Shift& sh : shifts) {
    double worst = 0.0;
    during_head_motion(b, sh, [&](const GazeOutput& o) { worst = std::max(worst, error_deg(o, sh.goal)); });
    EXPECT_GT(worst, 1.0) << "shift of " << sh.amplitude_deg << "° at " << b[sh.frame].t_s << " s";
  }
}

}  // namespace
}  // namespace mesen::gaze
