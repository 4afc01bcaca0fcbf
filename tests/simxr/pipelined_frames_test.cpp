// Pipelined frames (spec §10.4 "Frame Synchronization"): "A subsequent xrWaitFrame call must block
// until the previous frame has been begun with xrBeginFrame and must unblock independently of the
// corresponding call to xrEndFrame." An app may wait on one thread and begin and end on another,
// as engines do, on the virtual clock and the real one alike.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <future>
#include <mutex>
#include <optional>
#include <thread>

#include "loader_client.hpp"
#include "scoped_env.hpp"

namespace mesen::simxr::test {
namespace {

using namespace std::chrono_literals;

XrResult end_empty_frame(XrSession session, XrTime display_time) {
  XrFrameEndInfo end{XR_TYPE_FRAME_END_INFO};
  end.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
  end.displayTime = display_time;
  return xrEndFrame(session, &end);
}

XrResult wait_once(XrSession session, XrFrameState* state) { return xrWaitFrame(session, nullptr, state); }

TEST(SimxrPipelinedFrames, SecondWaitBlocksUntilTheFirstFrameIsBegun) {
  const BegunSession begun;
  ASSERT_TRUE(begun.ok());
  const XrSession session = begun.handle();
  XrFrameState first{XR_TYPE_FRAME_STATE};
  ASSERT_EQ(xrWaitFrame(session, nullptr, &first), XR_SUCCESS);

  std::atomic<bool> begin_called{false};
  XrFrameState second{XR_TYPE_FRAME_STATE};
  auto waiting = std::async(std::launch::async, [&] {
    const XrResult r = wait_once(session, &second);
    return std::make_pair(r, begin_called.load());
  });
  // Still blocked a good while later: the first frame is not begun.
  EXPECT_EQ(waiting.wait_for(300ms), std::future_status::timeout);
  begin_called = true;
  ASSERT_EQ(xrBeginFrame(session, nullptr), XR_SUCCESS);
  ASSERT_EQ(waiting.wait_for(10s), std::future_status::ready);
  const auto [result, after_begin] = waiting.get();
  EXPECT_EQ(result, XR_SUCCESS);
  EXPECT_TRUE(after_begin) << "the second xrWaitFrame returned before xrBeginFrame was called";
  EXPECT_GT(second.predictedDisplayTime, first.predictedDisplayTime);
  // It unblocked without the first frame's xrEndFrame; that frame ends now, and the second begins.
  EXPECT_EQ(end_empty_frame(session, first.predictedDisplayTime), XR_SUCCESS);
  EXPECT_EQ(xrBeginFrame(session, nullptr), XR_SUCCESS);
  EXPECT_EQ(end_empty_frame(session, second.predictedDisplayTime), XR_SUCCESS);
}

TEST(SimxrPipelinedFrames, EndingTheSessionReleasesABlockedWait) {
  const BegunSession begun;
  ASSERT_TRUE(begun.ok());
  const XrSession session = begun.handle();
  XrFrameState first{XR_TYPE_FRAME_STATE};
  ASSERT_EQ(xrWaitFrame(session, nullptr, &first), XR_SUCCESS);
  XrFrameState second{XR_TYPE_FRAME_STATE};
  auto waiting = std::async(std::launch::async, [&] { return wait_once(session, &second); });
  EXPECT_EQ(waiting.wait_for(100ms), std::future_status::timeout);
  ASSERT_EQ(xrRequestExitSession(session), XR_SUCCESS);
  ASSERT_EQ(xrEndSession(session), XR_SUCCESS);
  ASSERT_EQ(waiting.wait_for(10s), std::future_status::ready);
  EXPECT_EQ(waiting.get(), XR_ERROR_SESSION_NOT_RUNNING);
}

// Frame states handed from the waiting thread to the rendering one.
struct Handoff {
  std::mutex mutex;
  std::condition_variable changed;
  std::deque<XrFrameState> frames;
  size_t most_queued = 0;

  void push(const XrFrameState& frame) {
    std::lock_guard lock(mutex);
    frames.push_back(frame);
    most_queued = std::max(most_queued, frames.size());
    changed.notify_all();
  }
  std::optional<XrFrameState> pop() {
    std::unique_lock lock(mutex);
    if (!changed.wait_for(lock, 10s, [&] { return !frames.empty(); })) return std::nullopt;
    const XrFrameState frame = frames.front();
    frames.pop_front();
    return frame;
  }
};

// Waits on one thread, begins and ends on this one, frame_count frames.
void run_pipelined(XrSession session, int frame_count) {
  Handoff handoff;
  std::atomic<int> wait_failures{0};
  std::thread waiter([&] {
    for (int i = 0; i < frame_count; ++i) {
      XrFrameState frame{XR_TYPE_FRAME_STATE};
      if (const XrResult r = xrWaitFrame(session, nullptr, &frame); r != XR_SUCCESS) {
        ADD_FAILURE() << "xrWaitFrame of frame " << i << " returned " << r;
        wait_failures += 1;
        return;
      }
      handoff.push(frame);
    }
  });
  XrTime previous = 0;
  int ended = 0;
  for (int i = 0; i < frame_count && wait_failures == 0; ++i) {
    const auto frame = handoff.pop();
    if (!frame) {
      ADD_FAILURE() << "no frame " << i << " from the waiting thread in 10 s";
      break;
    }
    EXPECT_GT(frame->predictedDisplayTime, previous) << "frame " << i;
    previous = frame->predictedDisplayTime;
    // Never CALL_ORDER_INVALID, and never DISCARDED: every begun frame is ended.
    // (EXPECT and break, not ASSERT: the waiting thread must be joined.)
    const XrResult began = xrBeginFrame(session, nullptr);
    EXPECT_EQ(began, XR_SUCCESS) << "frame " << i;
    const XrResult end = began == XR_SUCCESS ? end_empty_frame(session, frame->predictedDisplayTime) : began;
    EXPECT_EQ(end, XR_SUCCESS) << "frame " << i;
    if (end != XR_SUCCESS) break;
    ended += 1;
  }
  waiter.join();
  EXPECT_EQ(ended, frame_count);
  // The waiting thread never ran more than one frame ahead: its next xrWaitFrame blocked until
  // this thread began the frame it had handed over.
  EXPECT_EQ(handoff.most_queued, 1u);
}

TEST(SimxrPipelinedFrames, TwoThreadLoopRuns300FramesOnTheVirtualClock) {
  const BegunSession begun;
  ASSERT_TRUE(begun.ok());
  run_pipelined(begun.handle(), 300);
}

TEST(SimxrPipelinedFrames, TwoThreadLoopRuns300FramesOnTheRealClock) {
  ScopedScenario scenario("clock = \"real\"\n[display]\nrate_hz = 500\n");  // 300 frames in 0.6 s
  const BegunSession begun;
  ASSERT_TRUE(begun.ok());
  run_pipelined(begun.handle(), 300);
}

}  // namespace
}  // namespace mesen::simxr::test
