// Interval merging and the cursor that answers "speaking at t?".
#include <gtest/gtest.h>

#include "mesen/speech/voice_activity.hpp"

using namespace mesen::speech;

TEST(VoiceActivity, NormaliseSortsMergesAndDropsEmpty) {
  std::vector<Interval> v = {{5, 6}, {0, 1}, {0.5, 2}, {3, 3}, {2, 2.5}};
  normalise(v);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_DOUBLE_EQ(v[0].start_s, 0);
  EXPECT_DOUBLE_EQ(v[0].end_s, 2.5);  // touching intervals merge
  EXPECT_DOUBLE_EQ(v[1].start_s, 5);
}

TEST(VoiceActivity, CursorIsHalfOpen) {
  VoiceActivity a;
  a.per_seat = {{{1.0, 2.0}, {3.0, 4.0}}};
  ActivityCursor c(a);
  EXPECT_FALSE(c.speaking(0, 0.5));
  EXPECT_TRUE(c.speaking(0, 1.0));
  EXPECT_TRUE(c.speaking(0, 1.99));
  EXPECT_FALSE(c.speaking(0, 2.0));
  EXPECT_TRUE(c.speaking(0, 3.5));
  EXPECT_FALSE(c.speaking(0, 10.0));
  EXPECT_FALSE(c.speaking(5, 1.5));  // unknown seat
}
