// Pins the blinks of preset natural (GAZE_MODEL.md §4, §5): spontaneous rates in conversation and
// at rest, full closure, and blinks evoked by large gaze shifts.
#include <algorithm>
#include <vector>

#include <gtest/gtest.h>

#include "mesen/gaze/gaze_controller.hpp"
#include "mesen/gaze/preset.hpp"
#include "scene.hpp"

namespace mesen::gaze {
namespace {

using namespace mesen::gaze::testing;
using S = SpeechState;
constexpr double kDt = 1.0 / 90.0;
constexpr int kHalfHour = 90 * 60 * 30;

struct BlinkCount {
  int blinks = 0;
  double largest_shift_deg = 0.0;
};

BlinkCount count_blinks(std::initializer_list<S> states, std::uint64_t seed) {
  GazeController c(preset_natural(), Personality{}, seed);
  // Partner straight ahead, chest 7° below the face: no shift reaches the 33° of evoked blinks,
  // so only spontaneous ones count.
  Scene s = two_facing(2.0, 0.25);
  set_states(s, states);
  BlinkCount n;
  for (int k = 0; k < kHalfHour; ++k) {
    const GazeOutput o = c.update(kDt, s.inputs());
    n.blinks += o.blink_started ? 1 : 0;
    n.largest_shift_deg = std::max(n.largest_shift_deg, o.shift_amplitude_deg);
  }
  return n;
}

TEST(GazeBlinks, ConversationRateOverHalfAnHour) {
  const Blinks law = preset_natural().blink;
  ASSERT_DOUBLE_EQ(law.conversation_per_min, 26.0);  // Bentivoglio et al. 1997
  for (auto states : {std::vector<S>{S::Listening, S::SpeakingLong},
                      std::vector<S>{S::SpeakingLong, S::Listening}}) {
    const BlinkCount n = count_blinks({states[0], states[1]}, 31);
    ASSERT_LT(n.largest_shift_deg, law.evoked_threshold_deg);
    EXPECT_NEAR(n.blinks / 30.0, 26.0, 0.15 * 26.0) << speech_state_name(states[0]);
  }
}

TEST(GazeBlinks, RestRateWhenIdle) {
  const Blinks law = preset_natural().blink;
  ASSERT_DOUBLE_EQ(law.rest_per_min, 17.0);
  const BlinkCount n = count_blinks({S::Idle, S::Idle}, 32);
  ASSERT_LT(n.largest_shift_deg, law.evoked_threshold_deg);
  EXPECT_NEAR(n.blinks / 30.0, 17.0, 0.15 * 17.0);
}

TEST(GazeBlinks, TheLidClosesFullyDuringEveryBlink) {
  GazeController c(preset_natural(), Personality{}, 33);
  Scene s = two_facing();
  set_states(s, {S::Listening, S::SpeakingLong});
  const Blinks law = preset_natural().blink;
  const double blink_s = (law.closing_ms + law.closed_ms + law.opening_ms) / 1000.0;
  const std::vector<Frame> frames = record(c, s, 90 * 300, kDt);
  int blinks = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (!frames[i].out.blink_started) continue;
    double most = 0.0;
    for (std::size_t k = i; k < frames.size() && frames[k].t_s - frames[i].t_s < blink_s; ++k)
      most = std::max(most, frames[k].out.eyelid_closure);
    if (frames[i].t_s + blink_s > frames.back().t_s) continue;
    EXPECT_NEAR(most, 1.0, 1e-12) << frames[i].t_s;
    ++blinks;
  }
  EXPECT_GT(blinks, 50);
  for (const Frame& f : frames) {
    ASSERT_GE(f.out.eyelid_closure, 0.0);
    ASSERT_LE(f.out.eyelid_closure, 1.0);
  }
}

TEST(GazeBlinks, LargeShiftsEvokeBlinks) {
  // Evinger et al. 1994: ≈97% of gaze shifts over 33° come with a blink. Three seats at ±30°,
  // idle, so the partner (and with it the gaze) jumps between them.
  GazeController c(preset_natural(), Personality{}, 34);
  Scene s = three_around(30.0);
  set_states(s, {S::Idle, S::Idle, S::Idle});
  const Blinks law = preset_natural().blink;
  const double blink_s = (law.closing_ms + law.closed_ms + law.opening_ms) / 1000.0;
  double last_blink_s = -1e9;
  int large = 0, evoked = 0;
  for (const Frame& f : record(c, s, 90 * 1200, kDt)) {
    // Only shifts that find the eyes open can evoke a blink.
    if (f.out.shift_amplitude_deg > law.evoked_threshold_deg && f.t_s - last_blink_s >= blink_s) {
      ++large;
      evoked += f.out.blink_started ? 1 : 0;
    }
    if (f.out.blink_started) last_blink_s = f.t_s;
  }
  ASSERT_GT(large, 200);
  EXPECT_NEAR(static_cast<double>(evoked) / large, 0.97, 0.03);
}

}  // namespace
}  // namespace mesen::gaze
