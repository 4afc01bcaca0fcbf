// The cut list as CSV and as a CMX 3600 EDL, and the EDL read back.
#include "mesen/broadcast/cut_list.hpp"

#include <gtest/gtest.h>

namespace mesen::broadcast {
namespace {

const std::vector<Cut> kCuts = {
    {0.0, Shot{ShotKind::twoshot}, "start"},
    {2.5, Shot{ShotKind::closeup, 0}, "a new turn"},
    {7.9, Shot{ShotKind::over_shoulder, 1}, "a new turn"},
    {3725.1, Shot{ShotKind::wide}, "a long exchange"},
};
// The same with the second change a dissolve of one second.
const std::vector<Cut> kDissolved = {
    {0.0, Shot{ShotKind::twoshot}, "start"},
    {2.5, Shot{ShotKind::closeup, 0}, "a new turn", 1.0},
    {7.9, Shot{ShotKind::over_shoulder, 1}, "a new turn"},
};

TEST(CutList, TimecodesCountFramesFromTheStart) {
  EXPECT_EQ(timecode(0.0, 30), "00:00:00:00");
  EXPECT_EQ(timecode(2.5, 30), "00:00:02:15");
  EXPECT_EQ(timecode(3725.1, 30), "01:02:05:03");
  EXPECT_EQ(timecode(59.99, 60), "00:00:59:59");
}

TEST(CutList, TheCsvHasALinePerCut) {
  EXPECT_EQ(cuts_csv(kCuts),
            "t_s,camera,reason,dissolve_s\n0.000,twoshot,start,0.000\n2.500,closeup-a,a new turn,0.000\n"
            "7.900,ots-b,a new turn,0.000\n3725.100,wide,a long exchange,0.000\n");
  EXPECT_NE(cuts_csv(kDissolved).find("2.500,closeup-a,a new turn,1.000\n"), std::string::npos);
}

// A dissolve as CMX 3600 writes one: the outgoing shot for no time, then the incoming one with D
// and the length in frames under the same event number; it reads back as the same dissolve.
TEST(CutList, ADissolveIsAnEventOfTwoLinesAndReadsBack) {
  const std::string edl = cuts_edl(kDissolved, 10.0, 30, "t");
  EXPECT_NE(edl.find("002  TWOSHOT  V     C        00:00:02:15 00:00:02:15 00:00:02:15 00:00:02:15\n"
                     "002  CLOSEUPA V     D    030 00:00:02:15 00:00:07:27 00:00:02:15 00:00:07:27\n"
                     "* FROM CLIP NAME: twoshot\n* TO CLIP NAME: closeup-a\n"),
            std::string::npos)
      << edl;
  const std::vector<Cut> back = parse_cuts_edl(edl, 30, 2);
  ASSERT_EQ(back.size(), kDissolved.size()) << edl;
  for (size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(back[i].shot, kDissolved[i].shot) << i;
    EXPECT_NEAR(back[i].time_s, kDissolved[i].time_s, 0.5 / 30.0) << i;
    EXPECT_NEAR(back[i].dissolve_s, kDissolved[i].dissolve_s, 0.5 / 30.0) << i;
  }
  EXPECT_EQ(back[1].reason, "a new turn");
}

TEST(CutList, TheEdlHasAnEventPerShotInCmx3600Columns) {
  const std::string edl = cuts_edl(kCuts, 3730.0, 30, "mesen show");
  EXPECT_TRUE(edl.starts_with("TITLE: mesen show\nFCM: NON-DROP FRAME\n\n")) << edl;
  EXPECT_NE(edl.find("002  CLOSEUPA V     C        00:00:02:15 00:00:07:27 00:00:02:15 00:00:07:27\n"
                     "* FROM CLIP NAME: closeup-a\n* COMMENT: a new turn\n"),
            std::string::npos)
      << edl;
  EXPECT_NE(edl.find("004  WIDE     V     C        01:02:05:03 01:02:10:00"), std::string::npos) << edl;
}

TEST(CutList, TheEdlReadsBackToTheSameCuts) {
  const std::vector<Cut> back = parse_cuts_edl(cuts_edl(kCuts, 3730.0, 30, "t"), 30, 2);
  ASSERT_EQ(back.size(), kCuts.size());
  for (size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(back[i].shot, kCuts[i].shot) << i;
    EXPECT_EQ(back[i].reason, kCuts[i].reason) << i;
    EXPECT_NEAR(back[i].time_s, kCuts[i].time_s, 0.5 / 30.0) << i;
  }
}

TEST(CutList, ABrokenEdlIsRefusedNamingTheLine) {
  const auto error_of = [](const std::string& text) {
    try {
      parse_cuts_edl(text, 30, 2);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_of("TITLE: x\n\n001  WIDE     V     C        00:00:00:00 00:00:01:00 00:00:00:00 00:00:01:00\n"
                     "* FROM CLIP NAME: crane\n"),
            "EDL line 4: 'crane' is not a camera of this show");
  EXPECT_EQ(error_of("001  WIDE     V     C        00:00:00:00 00:00:01:40 00:00:00:00 00:00:01:40\n"),
            "EDL line 1: a timecode is not HH:MM:SS:FF at 30 fps");
  EXPECT_EQ(error_of("001  WIDE     A     C        00:00:00:00 00:00:01:00 00:00:00:00 00:00:01:00\n"),
            "EDL line 1: not a video cut or dissolve event: '001  WIDE     A     C        00:00:00:00 00:00:01:00 00:00:00:00 "
            "00:00:01:00'");
  EXPECT_EQ(error_of("001  WIDE     V     C        00:00:00:00 00:00:01:00 00:00:00:00 00:00:01:00\n"),
            "EDL: the last event has no clip name");
  EXPECT_EQ(error_of("* FROM CLIP NAME: wide\n"), "EDL line 1: a clip name before any event");
}

}  // namespace
}  // namespace mesen::broadcast
