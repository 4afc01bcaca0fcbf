// The scenario's recentre (session.recenter_at_s): LOCAL moves to the head where it is then (its
// position and yaw), announced by XrEventDataReferenceSpaceChangePending with the new LOCAL in the
// old; located before the change time, LOCAL is still the old one. What a participant recentring
// its seat handles.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>

#include "loader_client.hpp"
#include "scoped_env.hpp"

namespace mesen::simxr::test {
namespace {

// The head turns 30° left and moves 0.1 m right over the first second, then holds; the recentre
// comes at 2 s.
const char* turning_head = R"(
[session]
recenter_at_s = 2.0
[devices.hmd]
motion = "keyframes"
keyframes = [
  { t_s = 0.0, position = [0.0, 1.2, 0.0] },
  { t_s = 1.0, position = [0.1, 1.2, 0.0], yaw_deg = 30 },
]
)";

XrSpaceLocation locate(XrSpace space, XrSpace base, XrTime time) {
  XrSpaceLocation location{XR_TYPE_SPACE_LOCATION};
  EXPECT_EQ(xrLocateSpace(space, base, time, &location), XR_SUCCESS);
  return location;
}

// The yaw of a yaw-only rotation, in degrees.
double yaw_deg(const XrQuaternionf& q) { return 2.0 * std::atan2(q.y, q.w) * 180.0 / std::numbers::pi; }

TEST(SimxrRecenter, LocalMovesToTheHeadWithAChangePendingEvent) {
  ScopedScenario scenario(turning_head);
  const BegunSession begun;
  ASSERT_TRUE(begun.ok());
  const XrSpace local = reference_space(begun.handle(), XR_REFERENCE_SPACE_TYPE_LOCAL);
  const XrSpace stage = reference_space(begun.handle(), XR_REFERENCE_SPACE_TYPE_STAGE);
  const XrSpace view = reference_space(begun.handle(), XR_REFERENCE_SPACE_TYPE_VIEW);
  std::optional<XrEventDataReferenceSpaceChangePending> pending;
  XrTime first_display = 0;
  XrTime pending_frame_display = 0;
  for (int frame = 0; frame < 400 && !pending; ++frame) {
    XrFrameState state{XR_TYPE_FRAME_STATE};
    ASSERT_EQ(run_frame(begun.handle(), &state), XR_SUCCESS);
    if (first_display == 0) first_display = state.predictedDisplayTime;
    XrEventDataBuffer event{XR_TYPE_EVENT_DATA_BUFFER};
    while (xrPollEvent(begun.instance(), &event) == XR_SUCCESS) {
      if (event.type == XR_TYPE_EVENT_DATA_REFERENCE_SPACE_CHANGE_PENDING) {
        pending = reinterpret_cast<const XrEventDataReferenceSpaceChangePending&>(event);
        pending_frame_display = state.predictedDisplayTime;
      }
      event = {XR_TYPE_EVENT_DATA_BUFFER};
    }
  }
  ASSERT_TRUE(pending) << "no XrEventDataReferenceSpaceChangePending in 400 frames";
  EXPECT_EQ(pending->session, begun.handle());
  EXPECT_EQ(pending->referenceSpaceType, XR_REFERENCE_SPACE_TYPE_LOCAL);
  EXPECT_EQ(pending->changeTime, pending_frame_display);
  // At the first frame displayed from 2 s on (the session's clock origin is a period before the
  // first display).
  const double change_s = static_cast<double>(pending->changeTime - first_display) * 1e-9 + 1.0 / 90.0;
  EXPECT_GE(change_s, 2.0 - 1e-6);
  EXPECT_LT(change_s, 2.0 + 1.0 / 90.0 + 1e-6);
  // The new LOCAL in the old: 0.1 m to the right, turned 30° left.
  ASSERT_TRUE(pending->poseValid);
  EXPECT_NEAR(pending->poseInPreviousSpace.position.x, 0.1f, 1e-5f);
  EXPECT_NEAR(pending->poseInPreviousSpace.position.y, 0.0f, 1e-5f);
  EXPECT_NEAR(pending->poseInPreviousSpace.position.z, 0.0f, 1e-5f);
  EXPECT_NEAR(yaw_deg(pending->poseInPreviousSpace.orientation), 30.0, 1e-3);
  // Before the change time LOCAL is the old one, from it the new one.
  const XrSpaceLocation before = locate(local, stage, pending->changeTime - 1);
  const XrSpaceLocation after = locate(local, stage, pending->changeTime);
  EXPECT_NEAR(before.pose.position.x, 0.0f, 1e-5f);
  EXPECT_NEAR(yaw_deg(before.pose.orientation), 0.0, 1e-3);
  EXPECT_NEAR(after.pose.position.x, 0.1f, 1e-5f);
  EXPECT_NEAR(yaw_deg(after.pose.orientation), 30.0, 1e-3);
  // The head, still, is now at LOCAL's origin facing along its −Z.
  const XrSpaceLocation head = locate(view, local, pending->changeTime);
  EXPECT_NEAR(head.pose.position.x, 0.0f, 1e-5f);
  EXPECT_NEAR(head.pose.position.z, 0.0f, 1e-5f);
  EXPECT_NEAR(yaw_deg(head.pose.orientation), 0.0, 1e-3);
}

TEST(SimxrRecenter, NoRecentreWithoutTheScenarioAskingForIt) {
  const BegunSession begun;
  ASSERT_TRUE(begun.ok());
  for (int frame = 0; frame < 300; ++frame) {
    ASSERT_EQ(run_frame(begun.handle()), XR_SUCCESS);
    XrEventDataBuffer event{XR_TYPE_EVENT_DATA_BUFFER};
    while (xrPollEvent(begun.instance(), &event) == XR_SUCCESS) {
      EXPECT_NE(event.type, XR_TYPE_EVENT_DATA_REFERENCE_SPACE_CHANGE_PENDING) << "frame " << frame;
      event = {XR_TYPE_EVENT_DATA_BUFFER};
    }
  }
}

}  // namespace
}  // namespace mesen::simxr::test
