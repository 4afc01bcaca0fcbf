// Deferred destruction runs when the slot comes round again, last deferred first.
#include "mesen/render/deletion_queue.hpp"

#include <gtest/gtest.h>

#include <string>

namespace mesen::render {
namespace {

TEST(DeletionQueue, RunsASlotsObjectsWhenThatSlotComesRoundAgain) {
  std::string log;
  DeletionQueue q(2);
  q.begin_frame(0);
  q.defer([&] { log += "a"; });
  q.defer([&] { log += "b"; });
  q.begin_frame(1);  // frame 0 may still be on the GPU
  EXPECT_EQ(log, "");
  q.defer([&] { log += "c"; });
  q.begin_frame(0);  // frame 0's fence was waited on
  EXPECT_EQ(log, "ba");
  EXPECT_EQ(q.pending(), 1u);
  q.flush_all();
  EXPECT_EQ(log, "bac");
}

TEST(DeletionQueue, RunsWhatIsLeftWhenDestroyed) {
  int runs = 0;
  {
    DeletionQueue q(3);
    q.defer([&] { ++runs; });
  }
  EXPECT_EQ(runs, 1);
}

TEST(DeletionQueue, RejectsASlotItDoesNotHave) {
  DeletionQueue q(2);
  EXPECT_THROW(q.begin_frame(2), std::out_of_range);
  EXPECT_THROW(DeletionQueue(0), std::invalid_argument);
}

}  // namespace
}  // namespace mesen::render
