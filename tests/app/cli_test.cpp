// The shared command-line layer: numeric validators and the nearest command to a mistyped one.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cli/top_level.hpp"
#include "cli/validators.hpp"

namespace mesen::app::cli {
namespace {

// What the validator says of text ("" when it accepts it).
std::string check(const CLI::Validator& v, std::string text) { return v(text); }

TEST(CliValidators, FiniteInAcceptsNumbersInRangeOnly) {
  const CLI::Validator v = finite_in(-180.0, 180.0);
  for (const char* good : {"0", "20", "-180", "180", "+12.5", "1e2", "-0.0"}) EXPECT_EQ(check(v, good), "") << good;
  EXPECT_EQ(check(v, "20deg"), "'20deg' is not a number");
  EXPECT_EQ(check(v, ""), "'' is not a number");
  EXPECT_EQ(check(v, "twenty"), "'twenty' is not a number");
  EXPECT_EQ(check(v, "nan"), "'nan' is not a finite number");
  EXPECT_EQ(check(v, "-inf"), "'-inf' is not a finite number");
  EXPECT_EQ(check(v, "1e400"), "'1e400' is beyond what a number can hold");
  EXPECT_EQ(check(v, "180.5"), "180.5 is not in -180 … 180");
}

TEST(CliValidators, IntegerInRefusesFractionsAndRange) {
  const CLI::Validator v = integer_in(2, 16);
  EXPECT_EQ(check(v, "2"), "");
  EXPECT_EQ(check(v, "16"), "");
  EXPECT_EQ(check(v, "2.5"), "'2.5' is not a whole number");
  EXPECT_EQ(check(v, "1e1"), "'1e1' is not a whole number");
  EXPECT_EQ(check(v, "17"), "17 is not in 2 … 16");
  EXPECT_EQ(check(v, "99999999999999999999"), "99999999999999999999 is not in 2 … 16");
}

TEST(CliValidators, SeedIsAnUnsignedWholeNumber) {
  const CLI::Validator v = seed_value();
  EXPECT_EQ(check(v, "0"), "");
  EXPECT_EQ(check(v, "18446744073709551615"), "");
  EXPECT_NE(check(v, "-1"), "");  // not wrapped round to 2^64 - 1
  EXPECT_NE(check(v, "18446744073709551616"), "");
  EXPECT_NE(check(v, "7.5"), "");
  EXPECT_NE(check(v, ""), "");
}

TEST(CliNearestCommand, CaseAndTyposFindTheCommand) {
  const std::vector<std::string> commands{"gaze-split", "gaze-sim", "render", "render-bench", "vad", "vad-eval"};
  EXPECT_EQ(nearest_command("gaze-simm", commands), "gaze-sim");
  EXPECT_EQ(nearest_command("Render", commands), "render");
  EXPECT_EQ(nearest_command("rendr", commands), "render");
  EXPECT_EQ(nearest_command("vad-evl", commands), "vad-eval");
  EXPECT_EQ(nearest_command("banana", commands), "");
  EXPECT_EQ(nearest_command("x", commands), "");
}

}  // namespace
}  // namespace mesen::app::cli
