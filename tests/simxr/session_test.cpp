// The session lifecycle of spec §9.3 through the real loader: states in order, and the spec's
// error codes for calls in the wrong state or order.
#include <gtest/gtest.h>

#include <vector>

#include "loader_client.hpp"

namespace mesen::simxr::test {
namespace {

using States = std::vector<XrSessionState>;

TEST(SimxrSession, WithoutHeadlessNeedsAGraphicsBinding) {
  Client client(std::vector<const char*>{});
  ASSERT_EQ(client.create_result, XR_SUCCESS);
  Session session(client);
  EXPECT_EQ(session.create_result, XR_ERROR_GRAPHICS_DEVICE_INVALID);
}

TEST(SimxrSession, OnePerInstance) {
  Client client;
  ASSERT_EQ(client.create_result, XR_SUCCESS);
  Session first(client);
  ASSERT_EQ(first.create_result, XR_SUCCESS);
  Session second(client);
  EXPECT_EQ(second.create_result, XR_ERROR_LIMIT_REACHED);
}

TEST(SimxrSession, FullLifecycleSendsEveryStateInOrder) {
  Client client;
  ASSERT_EQ(client.create_result, XR_SUCCESS);
  Session session(client);
  ASSERT_EQ(session.create_result, XR_SUCCESS);
  EXPECT_EQ(poll_states(client.instance), (States{XR_SESSION_STATE_IDLE, XR_SESSION_STATE_READY}));

  ASSERT_EQ(begin_stereo(session.session), XR_SUCCESS);
  EXPECT_EQ(poll_states(client.instance), States{});

  XrFrameState frame{XR_TYPE_FRAME_STATE};
  ASSERT_EQ(xrWaitFrame(session.session, nullptr, &frame), XR_SUCCESS);
  EXPECT_EQ(poll_states(client.instance), States{XR_SESSION_STATE_SYNCHRONIZED});
  EXPECT_FALSE(frame.shouldRender);  // synchronized but not yet visible
  ASSERT_EQ(xrBeginFrame(session.session, nullptr), XR_SUCCESS);
  XrFrameEndInfo end{XR_TYPE_FRAME_END_INFO};
  end.displayTime = frame.predictedDisplayTime;
  end.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
  ASSERT_EQ(xrEndFrame(session.session, &end), XR_SUCCESS);
  EXPECT_EQ(poll_states(client.instance), (States{XR_SESSION_STATE_VISIBLE, XR_SESSION_STATE_FOCUSED}));
  ASSERT_EQ(run_frame(session.session, &frame), XR_SUCCESS);
  EXPECT_TRUE(frame.shouldRender);

  ASSERT_EQ(xrRequestExitSession(session.session), XR_SUCCESS);
  EXPECT_EQ(poll_states(client.instance),
            (States{XR_SESSION_STATE_VISIBLE, XR_SESSION_STATE_SYNCHRONIZED, XR_SESSION_STATE_STOPPING}));
  ASSERT_EQ(xrEndSession(session.session), XR_SUCCESS);
  EXPECT_EQ(poll_states(client.instance), (States{XR_SESSION_STATE_IDLE, XR_SESSION_STATE_EXITING}));
}

TEST(SimxrSession, EventsNameTheSessionAndKeepTimeOrder) {
  const BegunSession begun;
  ASSERT_TRUE(begun.ok());
  const XrSession session = begun.handle();
  for (int i = 0; i < 3; ++i) ASSERT_EQ(run_frame(session), XR_SUCCESS);
  ASSERT_EQ(xrRequestExitSession(session), XR_SUCCESS);
  XrTime previous = 0;
  int count = 0;
  for (;;) {
    XrEventDataBuffer event{XR_TYPE_EVENT_DATA_BUFFER};
    const XrResult r = xrPollEvent(begun.instance(), &event);
    if (r == XR_EVENT_UNAVAILABLE) break;
    ASSERT_EQ(r, XR_SUCCESS);
    ASSERT_EQ(event.type, XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED);
    const auto& changed = reinterpret_cast<const XrEventDataSessionStateChanged&>(event);
    EXPECT_EQ(changed.session, session);
    EXPECT_GT(changed.time, 0);
    EXPECT_GE(changed.time, previous);
    previous = changed.time;
    ++count;
  }
  EXPECT_EQ(count, 8);  // IDLE READY SYNCHRONIZED VISIBLE FOCUSED VISIBLE SYNCHRONIZED STOPPING
}

TEST(SimxrSession, WrongStateCallsReturnTheSpecErrors) {
  Client client;
  ASSERT_EQ(client.create_result, XR_SUCCESS);
  Session session(client);
  ASSERT_EQ(session.create_result, XR_SUCCESS);
  XrFrameState frame{XR_TYPE_FRAME_STATE};
  // Not running yet.
  EXPECT_EQ(xrWaitFrame(session.session, nullptr, &frame), XR_ERROR_SESSION_NOT_RUNNING);
  EXPECT_EQ(xrBeginFrame(session.session, nullptr), XR_ERROR_SESSION_NOT_RUNNING);
  EXPECT_EQ(xrEndSession(session.session), XR_ERROR_SESSION_NOT_RUNNING);
  EXPECT_EQ(xrRequestExitSession(session.session), XR_ERROR_SESSION_NOT_RUNNING);
  XrSessionBeginInfo mono{XR_TYPE_SESSION_BEGIN_INFO};
  mono.primaryViewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_MONO;
  EXPECT_EQ(xrBeginSession(session.session, &mono), XR_ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED);

  ASSERT_EQ(begin_stereo(session.session), XR_SUCCESS);
  EXPECT_EQ(begin_stereo(session.session), XR_ERROR_SESSION_RUNNING);
  EXPECT_EQ(xrEndSession(session.session), XR_ERROR_SESSION_NOT_STOPPING);

  // After an exit: IDLE then EXITING, and never READY again.
  ASSERT_EQ(xrRequestExitSession(session.session), XR_SUCCESS);
  ASSERT_EQ(xrEndSession(session.session), XR_SUCCESS);
  EXPECT_EQ(begin_stereo(session.session), XR_ERROR_SESSION_NOT_READY);
  EXPECT_EQ(xrEndSession(session.session), XR_ERROR_SESSION_NOT_RUNNING);
}

TEST(SimxrSession, ExitBeforeAnyFrameGoesThroughSynchronized) {
  const BegunSession begun;
  ASSERT_TRUE(begun.ok());
  const XrSession session = begun.handle();
  EXPECT_EQ(poll_states(begun.instance()), (States{XR_SESSION_STATE_IDLE, XR_SESSION_STATE_READY}));
  ASSERT_EQ(xrRequestExitSession(session), XR_SUCCESS);
  EXPECT_EQ(poll_states(begun.instance()), (States{XR_SESSION_STATE_SYNCHRONIZED, XR_SESSION_STATE_STOPPING}));
}

TEST(SimxrSession, DestroyedSessionIsAnInvalidHandle) {
  Client client;
  ASSERT_EQ(client.create_result, XR_SUCCESS);
  XrSessionCreateInfo info{XR_TYPE_SESSION_CREATE_INFO};
  info.systemId = client.system;
  XrSession session = XR_NULL_HANDLE;
  ASSERT_EQ(xrCreateSession(client.instance, &info, &session), XR_SUCCESS);
  ASSERT_EQ(xrDestroySession(session), XR_SUCCESS);
  EXPECT_EQ(begin_stereo(session), XR_ERROR_HANDLE_INVALID);
  EXPECT_EQ(poll_states(client.instance), States{});  // its queued events went with it
  Session again(client);  // the one session slot is free again
  EXPECT_EQ(again.create_result, XR_SUCCESS);
}

}  // namespace
}  // namespace mesen::simxr::test
