// The frame loop on the virtual clock: display times one 90 Hz period apart and strictly
// increasing, wait/begin/end order errors, xrEndFrame's checks, and STOPPING after N frames.
#include <gtest/gtest.h>

#include <vector>

#include "loader_client.hpp"
#include "scoped_env.hpp"

namespace mesen::simxr::test {
namespace {

using States = std::vector<XrSessionState>;
constexpr XrDuration period_90hz_ns = 1'000'000'000 / 90;  // 11 111 111 ns

TEST(SimxrFrameLoop, PredictedDisplayTimeStrictlyIncreasesByOnePeriod) {
  const BegunSession begun;
  ASSERT_TRUE(begun.ok());
  const XrSession session = begun.handle();
  XrTime previous = 0;
  for (int i = 0; i < 300; ++i) {
    XrFrameState frame{XR_TYPE_FRAME_STATE};
    ASSERT_EQ(run_frame(session, &frame), XR_SUCCESS) << "frame " << i;
    EXPECT_EQ(frame.predictedDisplayPeriod, period_90hz_ns);
    EXPECT_GT(frame.predictedDisplayTime, previous) << "frame " << i;
    if (i > 0) {
      EXPECT_EQ(frame.predictedDisplayTime - previous, period_90hz_ns) << "frame " << i;
    }
    previous = frame.predictedDisplayTime;
  }
}

TEST(SimxrFrameLoop, WaitBeginEndOutOfOrderIsCallOrderInvalid) {
  const BegunSession begun;
  ASSERT_TRUE(begun.ok());
  const XrSession session = begun.handle();
  XrFrameEndInfo end{XR_TYPE_FRAME_END_INFO};
  end.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
  end.displayTime = 1;
  EXPECT_EQ(xrBeginFrame(session, nullptr), XR_ERROR_CALL_ORDER_INVALID);  // no xrWaitFrame
  EXPECT_EQ(xrEndFrame(session, &end), XR_ERROR_CALL_ORDER_INVALID);      // no xrBeginFrame

  XrFrameState frame{XR_TYPE_FRAME_STATE};
  ASSERT_EQ(xrWaitFrame(session, nullptr, &frame), XR_SUCCESS);
  ASSERT_EQ(xrBeginFrame(session, nullptr), XR_SUCCESS);
  EXPECT_EQ(xrBeginFrame(session, nullptr), XR_ERROR_CALL_ORDER_INVALID);  // that wait is used up
  ASSERT_EQ(xrWaitFrame(session, nullptr, &frame), XR_SUCCESS);
  EXPECT_EQ(xrBeginFrame(session, nullptr), XR_FRAME_DISCARDED);  // the previous frame never ended
  end.displayTime = frame.predictedDisplayTime;
  EXPECT_EQ(xrEndFrame(session, &end), XR_SUCCESS);
  EXPECT_EQ(xrEndFrame(session, &end), XR_ERROR_CALL_ORDER_INVALID);
}

TEST(SimxrFrameLoop, EndFrameChecksBlendModeTimeAndLayers) {
  const BegunSession begun;
  ASSERT_TRUE(begun.ok());
  const XrSession session = begun.handle();
  XrFrameState frame{XR_TYPE_FRAME_STATE};
  ASSERT_EQ(xrWaitFrame(session, nullptr, &frame), XR_SUCCESS);
  ASSERT_EQ(xrBeginFrame(session, nullptr), XR_SUCCESS);
  XrFrameEndInfo end{XR_TYPE_FRAME_END_INFO};
  end.displayTime = frame.predictedDisplayTime;
  end.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_ADDITIVE;
  EXPECT_EQ(xrEndFrame(session, &end), XR_ERROR_ENVIRONMENT_BLEND_MODE_UNSUPPORTED);
  end.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
  end.displayTime = 0;
  EXPECT_EQ(xrEndFrame(session, &end), XR_ERROR_TIME_INVALID);
  end.displayTime = frame.predictedDisplayTime;
  XrCompositionLayerProjection projection{XR_TYPE_COMPOSITION_LAYER_PROJECTION};
  const XrCompositionLayerBaseHeader* layers[] = {
      reinterpret_cast<const XrCompositionLayerBaseHeader*>(&projection)};
  end.layerCount = 1;
  end.layers = layers;
  EXPECT_EQ(xrEndFrame(session, &end), XR_ERROR_HANDLE_INVALID);  // its space is no space
  end.layerCount = 0;
  end.layers = nullptr;
  EXPECT_EQ(xrEndFrame(session, &end), XR_SUCCESS);
}

TEST(SimxrFrameLoop, ExitAfterFramesSendsStoppingAfterTheNthFrame) {
  ScopedEnv exit_after("MESEN_SIMXR_EXIT_AFTER_FRAMES", "5");
  const BegunSession begun;
  ASSERT_TRUE(begun.ok());
  const XrSession session = begun.handle();
  EXPECT_EQ(poll_states(begun.instance()), (States{XR_SESSION_STATE_IDLE, XR_SESSION_STATE_READY}));
  ASSERT_EQ(run_frame(session), XR_SUCCESS);
  EXPECT_EQ(poll_states(begun.instance()),
            (States{XR_SESSION_STATE_SYNCHRONIZED, XR_SESSION_STATE_VISIBLE, XR_SESSION_STATE_FOCUSED}));
  for (int frame = 2; frame <= 4; ++frame) {
    ASSERT_EQ(run_frame(session), XR_SUCCESS);
    EXPECT_EQ(poll_states(begun.instance()), States{}) << "frame " << frame;
  }
  ASSERT_EQ(run_frame(session), XR_SUCCESS);  // the 5th
  EXPECT_EQ(poll_states(begun.instance()),
            (States{XR_SESSION_STATE_VISIBLE, XR_SESSION_STATE_SYNCHRONIZED, XR_SESSION_STATE_STOPPING}));
  ASSERT_EQ(xrEndSession(session), XR_SUCCESS);
  EXPECT_EQ(poll_states(begun.instance()), (States{XR_SESSION_STATE_IDLE, XR_SESSION_STATE_EXITING}));
}

TEST(SimxrFrameLoop, ExitAfterFramesMustBeAPositiveCount) {
  // Read with the scenario at xrCreateInstance, so a bad value stops the app there.
  ScopedEnv exit_after("MESEN_SIMXR_EXIT_AFTER_FRAMES", "five");
  Client client;
  EXPECT_EQ(client.create_result, XR_ERROR_RUNTIME_FAILURE);
}

}  // namespace
}  // namespace mesen::simxr::test
