// RTTM reading: seats from speaker names, merging, and errors that name the file and line.
#include <gtest/gtest.h>

#include <sstream>

#include "mesen/speech/rttm.hpp"

using namespace mesen::speech;

namespace {

VoiceActivity parse(const std::string& text) {
  std::istringstream in(text);
  return parse_rttm(in, "test.rttm");
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const RttmError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Rttm, SeatNamesMapToTheirIndex) {
  const VoiceActivity a = parse(
      "SPEAKER conv 1 0.50 1.25 <NA> <NA> seat1 <NA> <NA>\n"
      "SPEAKER conv 1 2.00 3.00 <NA> <NA> seat0 <NA> <NA>\n");
  ASSERT_EQ(a.seats(), 2);
  ASSERT_EQ(a.per_seat[1].size(), 1u);
  EXPECT_DOUBLE_EQ(a.per_seat[1][0].start_s, 0.5);
  EXPECT_DOUBLE_EQ(a.per_seat[1][0].end_s, 1.75);
  EXPECT_DOUBLE_EQ(a.per_seat[0][0].start_s, 2.0);
  EXPECT_DOUBLE_EQ(a.length_s, 5.0);
}

TEST(Rttm, OtherNamesMapInSortedOrder) {
  const VoiceActivity a = parse(
      "SPEAKER x 1 0 1 <NA> <NA> bob <NA> <NA>\n"
      "SPEAKER x 1 1 1 <NA> <NA> alice <NA> <NA>\n");
  ASSERT_EQ(a.seats(), 2);
  EXPECT_EQ(a.seat_names[0], "alice");
  EXPECT_EQ(a.seat_names[1], "bob");
  EXPECT_DOUBLE_EQ(a.per_seat[0][0].start_s, 1.0);
}

TEST(Rttm, OverlappingTurnsOfOneSpeakerMerge) {
  const VoiceActivity a = parse(
      "SPEAKER x 1 0 2 <NA> <NA> seat0 <NA> <NA>\n"
      "SPEAKER x 1 1.5 2 <NA> <NA> seat0 <NA> <NA>\n"
      "SPEAKER x 1 5 1 <NA> <NA> seat0 <NA> <NA>\n");
  ASSERT_EQ(a.per_seat[0].size(), 2u);
  EXPECT_DOUBLE_EQ(a.per_seat[0][0].end_s, 3.5);
}

TEST(Rttm, CommentsBlankLinesAndOtherTypesAreSkipped) {
  const VoiceActivity a = parse("# comment\n\n;; another\nLEXEME x 1 0 1 hi <NA> seat0 <NA> <NA>\n"
                                "SPEAKER x 1 0 1 <NA> <NA> seat0 <NA> <NA>\r\n");
  EXPECT_EQ(a.seats(), 1);
}

TEST(Rttm, TooFewFieldsIsAnErrorWithTheLine) {
  const std::string e = error_of("SPEAKER x 1 0 1 <NA> <NA> seat0 <NA> <NA>\nSPEAKER x 1 0\n");
  EXPECT_NE(e.find("test.rttm"), std::string::npos) << e;
  EXPECT_NE(e.find("line 2"), std::string::npos) << e;
  EXPECT_NE(e.find("8 fields"), std::string::npos) << e;
}

TEST(Rttm, BadNumbersAreErrors) {
  EXPECT_NE(error_of("SPEAKER x 1 abc 1 <NA> <NA> seat0 <NA> <NA>\n").find("start 'abc'"), std::string::npos);
  EXPECT_NE(error_of("SPEAKER x 1 1 -2 <NA> <NA> seat0 <NA> <NA>\n").find("duration '-2'"), std::string::npos);
  EXPECT_NE(error_of("SPEAKER x 1 nan 1 <NA> <NA> seat0 <NA> <NA>\n").find("start"), std::string::npos);
  EXPECT_NE(error_of("SPEAKER x 1 1e300 1 <NA> <NA> seat0 <NA> <NA>\n").find("plausible"), std::string::npos);
}

TEST(Rttm, EmptyOrForeignFilesAreErrors) {
  EXPECT_NE(error_of("").find("no SPEAKER lines"), std::string::npos);
  EXPECT_NE(error_of("\x89PNG\r\n garbage").find("no SPEAKER lines"), std::string::npos);
}

TEST(Rttm, MissingFileIsAnError) {
  try {
    read_rttm("/nonexistent/labels.rttm");
    FAIL() << "no error";
  } catch (const RttmError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/labels.rttm"), std::string::npos);
  }
}

TEST(Rttm, WriteThenReadGivesTheSameTurns) {
  VoiceActivity a;
  a.seat_names = {"seat0", "seat1"};
  a.per_seat = {{{0.25, 1.5}, {3.0, 4.125}}, {{1.0, 2.0}}};
  std::ostringstream out;
  write_rttm(out, a, "conv");
  std::istringstream in(out.str());
  const VoiceActivity b = parse_rttm(in, "round-trip");
  ASSERT_EQ(b.seats(), 2);
  ASSERT_EQ(b.per_seat[0].size(), 2u);
  EXPECT_NEAR(b.per_seat[0][1].end_s, 4.125, 1e-3);
  EXPECT_NEAR(b.per_seat[1][0].start_s, 1.0, 1e-3);
  EXPECT_NE(out.str().find("SPEAKER conv 1 0.250 1.250 <NA> <NA> seat0 <NA> <NA>"), std::string::npos);
}
