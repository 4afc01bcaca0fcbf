// Table rows judge shares against R with the right tolerance; JSON has the documented keys.
#include <gtest/gtest.h>

#include <cmath>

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

TEST(Report, LongHoldRowsUseTwoHundredthsAndFivePercent) {
  const auto preset = mesen::gaze::preset_paper();
  // 10 000 looks: the time and count imply less than ±0.02 and ±5%, which hold instead.
  auto rows = make_rows(preset, RunMode::Hold,
                        {{SpeechState::Listening, stats_with(15600, 11996.4, 10000, 15600)},  // 0.769, 1560 ms
                         {SpeechState::Idle, stats_with(10600, 5522.6, 10000, 10600)}});      // 0.521, 1060 ms
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_DOUBLE_EQ(rows[0].share_tolerance, 0.02);
  EXPECT_DOUBLE_EQ(rows[0].look_tolerance, 0.05);
  EXPECT_TRUE(rows[0].share_ok);
  EXPECT_TRUE(rows[0].look_ok);
  EXPECT_FALSE(rows[1].share_ok);
  EXPECT_FALSE(rows[1].look_ok);
  EXPECT_EQ(check_text(rows[1], RunMode::Hold), "SHARE OFF, LOOK OFF");
}

TEST(Report, ShortHoldRowsUseTheToleranceTheirTimeImplies) {
  const auto preset = mesen::gaze::preset_paper();
  StateStats listening = stats_with(60, 46.3, 25, 40);  // a minute: 25 looks of 1600 ms, share 0.772
  listening.share_variance_s2 = 20.0;                   // 4σ = 4·√20 / 60 ≈ 0.30
  const auto rows = make_rows(preset, RunMode::Hold, {{SpeechState::Listening, listening}});
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_NEAR(rows[0].share_tolerance, 4.0 * std::sqrt(20.0) / 60.0, 1e-12);
  EXPECT_NEAR(rows[0].look_tolerance, 2.0 / 5.0, 1e-12);  // 2 / √25
  EXPECT_TRUE(rows[0].share_ok);
  EXPECT_TRUE(rows[0].look_ok);
}

TEST(Report, TooLittleTimeIsNotJudgedInTheTableOrTheJson) {
  const auto preset = mesen::gaze::preset_paper();
  const auto rows = make_rows(preset, RunMode::Timeline, {{SpeechState::Listening, stats_with(10, 9, 0, 0)}});
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_FALSE(rows[0].judged);
  EXPECT_FALSE(rows[0].share_ok);
  EXPECT_EQ(check_text(rows[0], RunMode::Timeline), "too little time to judge");
  const std::string table = format_table(rows, RunMode::Timeline);
  EXPECT_NE(table.find("too little time to judge"), std::string::npos) << table;
  EXPECT_NE(table.find("–"), std::string::npos) << "no looks: no mean look, as the JSON's null\n" << table;
  const std::string json = format_json(rows);
  for (const char* key : {"\"judged\": false", "\"share_ok\": null", "\"mean_look_ms\": null",
                          "\"check\": \"too little time to judge\""})
    EXPECT_NE(json.find(key), std::string::npos) << key << " in " << json;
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
  EXPECT_EQ(json.rfind("{\n  \"rows\": [\n", 0), 0u) << json;
}

TEST(Report, JsonCarriesTheHumanFigures) {
  const auto preset = mesen::gaze::preset_paper();
  const auto rows = make_rows(preset, RunMode::Timeline, {{SpeechState::Listening, stats_with(100, 75, 10, 15)}});
  const std::vector<HumanFigure> figures{{"listener looks at speaker", "Argyle & Cook 1976", "≈ 75%", 0.74, "74.0%", true}};
  const std::string json = format_json(rows, {{"paper", figures}});
  EXPECT_NE(json.find("\"human_figures\": [\n    {\"preset\": \"paper\", \"figure\": \"listener looks at speaker\", "
                      "\"source\": \"Argyle & Cook 1976\", \"target\": \"≈ 75%\", \"measured\": 0.74, "
                      "\"measured_text\": \"74.0%\", \"ok\": true}"),
            std::string::npos)
      << json;
}
