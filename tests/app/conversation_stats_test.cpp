// On a generated conversation the share of time at the partner matches R in every state,
// within a tolerance derived from the time spent there (GAZE_MODEL.md §2, §6): this is what
// the stationary first draw buys.
#include <gtest/gtest.h>

#include "gazesim/simulation.hpp"
#include "mesen/speech/conversation_generator.hpp"

using namespace mesen::app;
using mesen::gaze::SpeechState;

namespace {

void expect_shares_match_R(const mesen::gaze::GazePreset& preset, std::uint64_t seed) {
  mesen::speech::ConversationShape shape;
  shape.length_s = 60.0 * 60.0;
  shape.seed = seed;
  const auto activity = mesen::speech::generate_conversation(shape);
  SimulationSetup setup;
  setup.preset = preset;
  setup.layout = circle_layout(2);
  setup.seed = seed;
  const SimulationStats stats = simulate_timeline(setup, activity);
  int judged = 0;
  for (int s = 0; s < mesen::gaze::kSpeechStateCount; ++s) {
    const auto state = static_cast<SpeechState>(s);
    const StateStats total = stats.state_total(state);
    if (total.time_s < 60.0) continue;  // too little time to judge
    ++judged;
    const double R = preset.gaze_for(state).share_R;
    EXPECT_NEAR(total.share(), R, total.share_tolerance())
        << preset.name << " " << mesen::gaze::speech_state_name(state) << " over " << total.time_s << " s";
    // The tolerance must be a real constraint, not a blanket.
    EXPECT_LT(total.share_tolerance(), 0.06) << mesen::gaze::speech_state_name(state);
  }
  EXPECT_GE(judged, 5);
}

}  // namespace

TEST(ConversationStats, PaperSharesMatchTableOneInEveryState) {
  expect_shares_match_R(mesen::gaze::preset_paper(), 11);
}

TEST(ConversationStats, NaturalSharesMatchItsTableInEveryState) {
  expect_shares_match_R(mesen::gaze::preset_natural(), 12);
}

// Without the stationary first draw (always starting with a fresh look) short states would
// show too much looking; check the effect the design relies on is visible: speech start
// (1 s long) lands at R, although its looks average 1.5 s.
TEST(ConversationStats, ShortStatesStillShowR) {
  mesen::speech::ConversationShape shape;
  shape.length_s = 90.0 * 60.0;
  shape.seed = 5;
  const auto activity = mesen::speech::generate_conversation(shape);
  SimulationSetup setup;
  setup.preset = mesen::gaze::preset_paper();
  setup.layout = circle_layout(2);
  setup.seed = 5;
  const StateStats start = simulate_timeline(setup, activity).state_total(SpeechState::SpeechStart);
  EXPECT_GT(start.segments, 200);
  EXPECT_NEAR(start.share(), 0.75, start.share_tolerance());
}
