// A long two-person simulation of preset `natural` lands within 10% of the human figures of
// GAZE_MODEL.md §5 (and above 70% for Kendon's two), while `paper` stays the paper.
#include <gtest/gtest.h>

#include "gazesim/report.hpp"
#include "gazesim/simulation.hpp"
#include "mesen/speech/conversation_generator.hpp"

using namespace mesen::app;

namespace {

std::vector<HumanFigure> figures_for(const mesen::gaze::GazePreset& preset, double minutes, std::uint64_t seed) {
  mesen::speech::ConversationShape shape;
  shape.length_s = minutes * 60.0;
  shape.seed = seed;
  SimulationSetup setup;
  setup.preset = preset;
  setup.layout = circle_layout(2);
  setup.seed = seed;
  mesen::gaze::Personality host;
  host.is_host = true;
  setup.personalities = {host, mesen::gaze::Personality{}};
  return human_figures(preset, simulate_timeline(setup, mesen::speech::generate_conversation(shape)));
}

}  // namespace

TEST(NaturalFigures, LandWithinTenPercentOfHumanFigures) {
  const auto figures = figures_for(mesen::gaze::preset_natural(), 120.0, 21);
  ASSERT_EQ(figures.size(), 7u);  // five of §5 + evoked blinks + saccade peak velocity
  EXPECT_NEAR(figures[0].measured, 0.75, 0.075) << figures[0].name;
  EXPECT_NEAR(figures[1].measured, 0.41, 0.041) << figures[1].name;
  EXPECT_GT(figures[2].measured, 0.70) << figures[2].name;
  EXPECT_GT(figures[3].measured, 0.70) << figures[3].name;
  EXPECT_NEAR(figures[4].measured, 26.0, 2.6) << figures[4].name;
  EXPECT_NEAR(figures[5].measured, 0.97, 0.097) << figures[5].name;  // blinks with shifts over 33°
  EXPECT_TRUE(figures[6].ok) << figures[6].name;                     // saccade peak velocity
  for (const auto& f : figures) EXPECT_TRUE(f.ok) << f.name;
}

TEST(NaturalFigures, PaperSpeakerLooksAsTableOneSays) {
  // Table 1 has the speaker at R 0.5–0.75, far above Argyle's 41%: the paper preset must not
  // be tuned toward it.
  const auto figures = figures_for(mesen::gaze::preset_paper(), 30.0, 22);
  EXPECT_GT(figures[1].measured, 0.55);
  EXPECT_DOUBLE_EQ(figures[4].measured, 0.0);  // no blinks in the paper
}
