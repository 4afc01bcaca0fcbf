// Table rows judge shares against R with the right tolerance; JSON has the documented keys.
#include <gtest/gtest.h>

#include "gazesim/report.hpp"

using namespace mesen::app;
using mesen::gaze::SpeechState;

namespace {

StateStats stats_with(double time_s, double at_partner_s, int looks, double look_s) {
  StateStats s;
  s.time_s = time_s;
  s.at_partner_s = at_partner_s;
  s.looks = looks;
  s.look_s = look_s;
  return s;
}

}  // namespace

TEST(Report, HoldRowsUseTwoHundredthsAndFivePercent) {
  const auto preset = mesen::gaze::preset_paper();
  auto rows = make_rows(preset, RunMode::Hold,
                        {{SpeechState::Listening, stats_with(100, 76.9, 10, 15.6)},     // 0.769, 1560 ms
                         {SpeechState::Idle, stats_with(100, 52.1, 10, 10.6)}});       // 0.521, 1060 ms
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_TRUE(rows[0].share_ok);
  EXPECT_TRUE(rows[0].look_ok);
  EXPECT_FALSE(rows[1].share_ok);
  EXPECT_FALSE(rows[1].look_ok);
}

TEST(Report, StatesWithoutTimeAreLeftOut) {
  const auto preset = mesen::gaze::preset_paper();
  auto rows = make_rows(preset, RunMode::Timeline, {{SpeechState::Yielding, StateStats{}}});
  EXPECT_TRUE(rows.empty());
}

TEST(Report, JsonRowsHaveTheDocumentedKeys) {
  const auto preset = mesen::gaze::preset_paper();
  const auto rows = make_rows(preset, RunMode::Hold, {{SpeechState::Listening, stats_with(100, 75, 10, 15)}});
  const std::string json = format_json(rows);
  for (const char* key : {"\"preset\": \"paper\"", "\"state\": \"listening\"", "\"R\": 0.75", "\"L_ms\": 1500",
                          "\"share_at_partner\": 0.75", "\"mean_look_ms\": 1500", "\"mean_averted_ms\": null",
                          "\"saccades_per_min\": 0", "\"blinks_per_min\": 0"})
    EXPECT_NE(json.find(key), std::string::npos) << key << " in " << json;
  EXPECT_EQ(json.front(), '[');
}
