// BlockSpace's offsets, worked out by hand from first fit with alignment.
#include "mesen/render/block_space.hpp"

#include <gtest/gtest.h>

namespace mesen::render {
namespace {

TEST(BlockSpace, BumpsThroughAnEmptyBlockAtTheAlignment) {
  BlockSpace space(1024);
  EXPECT_EQ(space.allocate(100, 16), 0u);
  EXPECT_EQ(space.allocate(10, 64), 128u);  // 100 rounded up to 64's next multiple
  EXPECT_EQ(space.allocate(8, 4), 100u);    // first fit: the gap 100..128 left by the alignment
  EXPECT_EQ(space.free_bytes(), 1024u - 118u);
}

TEST(BlockSpace, RefusesWhatDoesNotFit) {
  BlockSpace space(256);
  EXPECT_EQ(space.allocate(200, 1), 0u);
  EXPECT_FALSE(space.allocate(100, 1).has_value());
  EXPECT_FALSE(BlockSpace(256).allocate(257, 1).has_value());
  // 56 bytes are free at 200, but not at a multiple of 128 with room for 16.
  EXPECT_FALSE(space.allocate(16, 128).has_value());
}

TEST(BlockSpace, ReleaseMergesNeighboursBackIntoOneRange) {
  BlockSpace space(300);
  const auto a = space.allocate(100, 1);
  const auto b = space.allocate(100, 1);
  const auto c = space.allocate(100, 1);
  ASSERT_TRUE(a && b && c);
  EXPECT_EQ(space.free_range_count(), 0u);
  space.release(*a, 100);
  space.release(*c, 100);
  EXPECT_EQ(space.free_range_count(), 2u);
  space.release(*b, 100);
  EXPECT_EQ(space.free_range_count(), 1u);
  EXPECT_TRUE(space.empty());
  EXPECT_EQ(space.allocate(300, 1), 0u);  // the whole block again
}

TEST(BlockSpace, ReusesAFreedHoleFirst) {
  BlockSpace space(1000);
  space.allocate(100, 1);
  const auto hole = space.allocate(100, 1);
  space.allocate(100, 1);
  space.release(*hole, 100);
  EXPECT_EQ(space.allocate(50, 1), 100u);
  EXPECT_EQ(space.allocate(50, 1), 150u);
  EXPECT_EQ(space.allocate(50, 1), 300u);
}

TEST(BlockSpace, RejectsBadAlignmentAndDoubleRelease) {
  BlockSpace space(100);
  EXPECT_THROW(space.allocate(10, 3), std::invalid_argument);
  const auto a = space.allocate(10, 1);
  space.release(*a, 10);
  EXPECT_THROW(space.release(*a, 10), std::invalid_argument);
  EXPECT_THROW(space.release(95, 10), std::invalid_argument);
}

TEST(AlignUp, RoundsToTheNextMultiple) {
  EXPECT_EQ(align_up(0, 256), 0u);
  EXPECT_EQ(align_up(1, 256), 256u);
  EXPECT_EQ(align_up(256, 256), 256u);
  EXPECT_EQ(align_up(257, 256), 512u);
}

}  // namespace
}  // namespace mesen::render
