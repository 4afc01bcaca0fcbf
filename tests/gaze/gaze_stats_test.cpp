// Pins GAZE_MODEL.md §6 over hours of virtual time: each speech state held still shows the share
// of time at the partner within ±0.02 of R and the mean look within ±5% of L; states held only
// briefly still show R from their first moment (§2's stationary first draw).
#include <cctype>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mesen/gaze/gaze_controller.hpp"
#include "mesen/gaze/preset.hpp"
#include "scene.hpp"

namespace mesen::gaze {
namespace {

using namespace mesen::gaze::testing;
using S = SpeechState;
constexpr int kHz = 90;
constexpr double kDt = 1.0 / kHz;

// The partner's state that goes with ours (two seats): a speaker has a listener, a listener a
// speaker, idle goes with idle.
S partner_state(S self) {
  switch (self) {
    case S::Listening: return S::SpeakingLong;
    case S::Idle: return S::Idle;
    default: return S::Listening;  // speaking, or yielding
  }
}

struct Row {
  std::string preset;
  S state;
  double share_R;  // GAZE_MODEL.md §2 Table 1 for paper; preset.cpp's table for natural
  double look_ms;  // L
};
void PrintTo(const Row& r, std::ostream* os) {
  *os << r.preset << " " << speech_state_name(r.state) << " (R " << r.share_R << ", L " << r.look_ms << " ms)";
}

std::string row_name(const ::testing::TestParamInfo<Row>& p) {
  std::string name = p.param.preset + "_";
  for (char ch : speech_state_name(p.param.state)) {
    if (ch == '<') name += "Under";
    else if (ch == '>') name += "Over";
    else if (std::isalnum(static_cast<unsigned char>(ch))) name += ch;
  }
  return name;
}

class StateHeldForTwoHours : public ::testing::TestWithParam<Row> {};

TEST_P(StateHeldForTwoHours, ShareIsRAndMeanLookIsL) {
  const Row& row = GetParam();
  const GazePreset preset = *preset_by_name(row.preset);
  ASSERT_DOUBLE_EQ(preset.gaze_for(row.state).share_R, row.share_R);
  ASSERT_DOUBLE_EQ(preset.gaze_for(row.state).mean_look_ms, row.look_ms);

  GazeController c(preset, Personality{}, 0x57a75 + static_cast<std::uint64_t>(row.state));
  Scene s = two_facing();
  set_states(s, {row.state, partner_state(row.state)});
  const GazeInputs in = s.inputs();

  const long frames = 2L * 3600 * kHz;
  long at_partner = 0;
  long run = 0;        // frames of the look in progress
  long run_start = 0;  // its first frame; a look already running at frame 0 is censored
  long runs = 0;
  long run_frames = 0;
  for (long k = 0; k < frames; ++k) {
    const bool looking = c.update(kDt, in).target.at_partner();
    at_partner += looking ? 1 : 0;
    if (looking) {
      if (run == 0) run_start = k;
      ++run;
    } else if (run > 0) {
      if (run_start > 0) {
        ++runs;
        run_frames += run;
      }
      run = 0;
    }
  }
  // The look still in progress at the end is censored too: it was never added.
  const double share = static_cast<double>(at_partner) / static_cast<double>(frames);
  const double mean_look_ms = 1000.0 * kDt * static_cast<double>(run_frames) / static_cast<double>(runs);
  std::printf("%s %s: share %.4f (R %.2f), mean look %.1f ms (L %.0f) over %ld looks\n",
              row.preset.c_str(), std::string(speech_state_name(row.state)).c_str(), share,
              row.share_R, mean_look_ms, row.look_ms, runs);
  EXPECT_NEAR(share, row.share_R, 0.02);
  ASSERT_GT(runs, 100);
  EXPECT_NEAR(mean_look_ms, row.look_ms, 0.05 * row.look_ms) << runs << " looks";
}

INSTANTIATE_TEST_SUITE_P(
    StatsPaperTable1, StateHeldForTwoHours,
    ::testing::Values(Row{"paper", S::SpeechStart, 0.75, 1500}, Row{"paper", S::SpeakingLong, 0.75, 1000},
                      Row{"paper", S::SpeakingShort, 0.50, 1000}, Row{"paper", S::Listening, 0.75, 1500},
                      Row{"paper", S::Idle, 0.50, 1000}),
    row_name);

INSTANTIATE_TEST_SUITE_P(
    StatsNatural, StateHeldForTwoHours,
    ::testing::Values(Row{"natural", S::SpeechStart, 0.15, 800}, Row{"natural", S::SpeakingShort, 0.40, 1000},
                      Row{"natural", S::SpeakingLong, 0.47, 1200}, Row{"natural", S::Listening, 0.75, 1800},
                      Row{"natural", S::Idle, 0.50, 1000}, Row{"natural", S::Yielding, 0.92, 1500}),
    row_name);

// Self alternates between two states every 0.5 s for 4 h of virtual time (at 30 Hz): far
// shorter than the episodes, so R must hold from each state's first moment.
struct Alternation {
  S first;
  S second;
  std::string name;
};
void PrintTo(const Alternation& a, std::ostream* os) { *os << a.name; }

class StatsShortStates : public ::testing::TestWithParam<Alternation> {};

TEST_P(StatsShortStates, ShareIsRFromTheFirstMomentOfEveryState) {
  const Alternation& alt = GetParam();
  const GazePreset preset = preset_paper();
  constexpr int hz = 30;
  constexpr int per_state = hz / 2;  // 0.5 s
  const long frames = 4L * 3600 * hz;
  GazeController c(preset, Personality{}, 0x5407);
  Scene s = two_facing();
  long at[2] = {0, 0}, total[2] = {0, 0};
  long first_at[2] = {0, 0}, first_total[2] = {0, 0};  // the first 100 ms of each state
  for (long k = 0; k < frames; ++k) {
    const int which = static_cast<int>((k / per_state) % 2);
    const S self = which == 0 ? alt.first : alt.second;
    set_states(s, {self, partner_state(self)});
    const bool looking = c.update(1.0 / hz, s.inputs()).target.at_partner();
    at[which] += looking ? 1 : 0;
    total[which] += 1;
    if (k % per_state < 3) {
      first_at[which] += looking ? 1 : 0;
      first_total[which] += 1;
    }
  }
  for (int which : {0, 1}) {
    const S state = which == 0 ? alt.first : alt.second;
    const double r = preset.gaze_for(state).share_R;
    std::printf("%s (R %.2f): share %.4f, in its first 100 ms %.4f\n",
                std::string(speech_state_name(state)).c_str(), r,
                static_cast<double>(at[which]) / static_cast<double>(total[which]),
                static_cast<double>(first_at[which]) / static_cast<double>(first_total[which]));
    // 14 400 states each: the share's standard error is below 0.0042.
    EXPECT_NEAR(static_cast<double>(at[which]) / static_cast<double>(total[which]), r, 0.02)
        << speech_state_name(state);
    EXPECT_NEAR(static_cast<double>(first_at[which]) / static_cast<double>(first_total[which]), r, 0.02)
        << speech_state_name(state) << ", first 100 ms";
  }
}

INSTANTIATE_TEST_SUITE_P(
    Stats, StatsShortStates,
    ::testing::Values(Alternation{S::Listening, S::Idle, "listeningIdle"},
                      Alternation{S::SpeechStart, S::SpeakingShort, "speechStartSpeakingShort"},
                      Alternation{S::SpeakingLong, S::Listening, "speakingLongListening"}),
    [](const ::testing::TestParamInfo<Alternation>& p) { return p.param.name; });

}  // namespace
}  // namespace mesen::gaze
