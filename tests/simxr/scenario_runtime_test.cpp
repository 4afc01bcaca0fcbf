// The scenario as an OpenXR app sees it through the loader: the display's rate and size, the
// head moving in xrLocateViews and xrLocateSpace (expected poses worked out by hand), LOCAL,
// STOPPING after N frames, session loss and its error codes, the real clock, a bad file.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "loader_client.hpp"
#include "scoped_env.hpp"

namespace mesen::simxr::test {
namespace {

using States = std::vector<XrSessionState>;
constexpr float tolerance = 1e-5f;

XrTime monotonic_ns() {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<XrTime>(now.tv_sec) * 1'000'000'000 + now.tv_nsec;
}

TEST(SimxrScenario, RateAndImageSizeComeFromTheScenario) {
  ScopedScenario scenario("[display]\nrate_hz = 100\neye_width_px = 800\neye_height_px = 600\n");
  Client client;
  ASSERT_EQ(client.create_result, XR_SUCCESS);
  uint32_t count = 0;
  std::vector<XrViewConfigurationView> views(2, {XR_TYPE_VIEW_CONFIGURATION_VIEW});
  ASSERT_EQ(xrEnumerateViewConfigurationViews(client.instance, client.system, XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO,
                                              2, &count, views.data()),
            XR_SUCCESS);
  for (const auto& v : views) {
    EXPECT_EQ(v.recommendedImageRectWidth, 800u);
    EXPECT_EQ(v.recommendedImageRectHeight, 600u);
  }
  Session session(client);
  ASSERT_EQ(session.create_result, XR_SUCCESS);
  ASSERT_EQ(begin_stereo(session.session), XR_SUCCESS);
  XrTime previous = 0;
  for (int i = 0; i < 5; ++i) {
    XrFrameState frame{XR_TYPE_FRAME_STATE};
    ASSERT_EQ(run_frame(session.session, &frame), XR_SUCCESS);
    EXPECT_EQ(frame.predictedDisplayPeriod, 10'000'000);  // 100 Hz
    if (i > 0) {
      EXPECT_EQ(frame.predictedDisplayTime - previous, 10'000'000);
    }
    previous = frame.predictedDisplayTime;
  }
  // Square pixels at 800×600: tan(half width) / tan(half height) = 800 / 600.
  const XrSpace view = reference_space(session.session, XR_REFERENCE_SPACE_TYPE_VIEW);
  std::vector<XrView> eyes;
  ASSERT_EQ(locate_views(session.session, view, previous, eyes), XR_SUCCESS);
  EXPECT_NEAR(std::tan(eyes[0].fov.angleRight) / std::tan(eyes[0].fov.angleUp), 800.0f / 600.0f, tolerance);
}

// The head goes from (0, 1.2, 0) facing −Z to (0.5, 1.2, 0) turned 90° left in 1 s.
const char* const turning_head = R"([display]
rate_hz = 100
[devices.hmd]
motion = "keyframes"
keyframes = [
  { t_s = 0.0, position = [0.0, 1.2, 0.0] },
  { t_s = 1.0, position = [0.5, 1.2, 0.0], yaw_deg = 90 },
]
)";

TEST(SimxrScenario, HeadMovesInLocateViewsAsTheScenarioSays) {
  ScopedScenario scenario(turning_head);
  const BegunSession begun;
  ASSERT_TRUE(begun.ok());
  const XrSession session = begun.handle();
  // Frame n is displayed at the clock origin + n · 10 ms: frame 50 at t = 0.5 s.
  XrFrameState frame{XR_TYPE_FRAME_STATE};
  for (int i = 0; i < 50; ++i) ASSERT_EQ(run_frame(session, &frame), XR_SUCCESS);
  const XrSpace stage = reference_space(session, XR_REFERENCE_SPACE_TYPE_STAGE);
  std::vector<XrView> eyes;
  ASSERT_EQ(locate_views(session, stage, frame.predictedDisplayTime, eyes), XR_SUCCESS);
  // Halfway: the head at (0.25, 1.2, 0) turned 45°; the left eye 31.5 mm to the head's left,
  // (−0.0315, 0, 0) turned 45° about +Y = (−0.0315 cos 45°, 0, +0.0315 sin 45°).
  const float c = 0.0315f * std::sqrt(0.5f);
  EXPECT_NEAR(eyes[0].pose.position.x, 0.25f - c, tolerance);
  EXPECT_NEAR(eyes[0].pose.position.y, 1.2f, tolerance);
  EXPECT_NEAR(eyes[0].pose.position.z, c, tolerance);
  EXPECT_NEAR(eyes[1].pose.position.x, 0.25f + c, tolerance);
  EXPECT_NEAR(eyes[1].pose.position.z, -c, tolerance);
  EXPECT_NEAR(eyes[0].pose.orientation.y, std::sin(std::numbers::pi_v<float> / 8), tolerance);
  EXPECT_NEAR(eyes[0].pose.orientation.w, std::cos(std::numbers::pi_v<float> / 8), tolerance);
  // After the last keyframe the head holds still there.
  for (int i = 0; i < 60; ++i) ASSERT_EQ(run_frame(session, &frame), XR_SUCCESS);
  ASSERT_EQ(locate_views(session, stage, frame.predictedDisplayTime, eyes), XR_SUCCESS);
  EXPECT_NEAR(eyes[0].pose.position.x, 0.5f, tolerance);  // the left eye is now 31.5 mm towards +Z
  EXPECT_NEAR(eyes[0].pose.position.z, 0.0315f, tolerance);
}

TEST(SimxrScenario, LocateSpaceGivesTheHeadsVelocity) {
  ScopedScenario scenario(turning_head);
  const BegunSession begun;
  ASSERT_TRUE(begun.ok());
  const XrSession session = begun.handle();
  XrFrameState frame{XR_TYPE_FRAME_STATE};
  for (int i = 0; i < 25; ++i) ASSERT_EQ(run_frame(session, &frame), XR_SUCCESS);  // t = 0.25 s
  const XrSpace view = reference_space(session, XR_REFERENCE_SPACE_TYPE_VIEW);
  const XrSpace stage = reference_space(session, XR_REFERENCE_SPACE_TYPE_STAGE);
  const XrSpace local = reference_space(session, XR_REFERENCE_SPACE_TYPE_LOCAL);
  XrSpaceVelocity velocity{XR_TYPE_SPACE_VELOCITY};
  XrSpaceLocation location{XR_TYPE_SPACE_LOCATION, &velocity};
  ASSERT_EQ(xrLocateSpace(view, stage, frame.predictedDisplayTime, &location), XR_SUCCESS);
  EXPECT_NEAR(location.pose.position.x, 0.125f, tolerance);
  // In stage: 0.5 m/s along +X, 90°/s about +Y.
  ASSERT_TRUE(velocity.velocityFlags & XR_SPACE_VELOCITY_LINEAR_VALID_BIT);
  EXPECT_NEAR(velocity.linearVelocity.x, 0.5f, tolerance);
  EXPECT_NEAR(velocity.linearVelocity.z, 0.0f, tolerance);
  EXPECT_NEAR(velocity.angularVelocity.y, std::numbers::pi_v<float> / 2, tolerance);
  // LOCAL is where the head was at t = 0: the head is 0.125 m to its right at t = 0.25 s.
  ASSERT_EQ(xrLocateSpace(view, local, frame.predictedDisplayTime, &location), XR_SUCCESS);
  EXPECT_NEAR(location.pose.position.x, 0.125f, tolerance);
  EXPECT_NEAR(location.pose.position.y, 0.0f, tolerance);
  // The stage seen from the head turns the other way.
  ASSERT_EQ(xrLocateSpace(stage, view, frame.predictedDisplayTime, &location), XR_SUCCESS);
  EXPECT_NEAR(velocity.angularVelocity.y, -std::numbers::pi_v<float> / 2, tolerance);
}

TEST(SimxrScenario, LocalIsTheStartingHeadGravityAligned) {
  ScopedScenario scenario("[devices.hmd]\nposition = [0.3, 1.1, -0.2]\nyaw_deg = 30\npitch_deg = -20\nroll_deg = 5\n");
  Client client;
  ASSERT_EQ(client.create_result, XR_SUCCESS);
  Session session(client);
  ASSERT_EQ(session.create_result, XR_SUCCESS);
  const XrSpace local = reference_space(session.session, XR_REFERENCE_SPACE_TYPE_LOCAL);
  const XrSpace stage = reference_space(session.session, XR_REFERENCE_SPACE_TYPE_STAGE);
  XrSpaceLocation location{XR_TYPE_SPACE_LOCATION};
  ASSERT_EQ(xrLocateSpace(local, stage, 1'000'000'000, &location), XR_SUCCESS);
  EXPECT_NEAR(location.pose.position.x, 0.3f, tolerance);
  EXPECT_NEAR(location.pose.position.y, 1.1f, tolerance);
  EXPECT_NEAR(location.pose.position.z, -0.2f, tolerance);
  // Only the yaw: 30° about +Y, (0, sin 15°, 0, cos 15°). The head's roll shifts where its forward
  // points only when pitched; with roll applied last (about its own forward) it does not.
  EXPECT_NEAR(location.pose.orientation.x, 0.0f, tolerance);
  EXPECT_NEAR(location.pose.orientation.y, std::sin(15.0f * std::numbers::pi_v<float> / 180), tolerance);
  EXPECT_NEAR(location.pose.orientation.z, 0.0f, tolerance);
  EXPECT_NEAR(location.pose.orientation.w, std::cos(15.0f * std::numbers::pi_v<float> / 180), tolerance);
}

TEST(SimxrScenario, StopAfterFramesAndTheVariableThatWins) {
  {
    ScopedScenario scenario("[session]\nstop_after_frames = 3\n");
    const BegunSession begun;
    ASSERT_TRUE(begun.ok());
    for (int i = 0; i < 2; ++i) ASSERT_EQ(run_frame(begun.handle()), XR_SUCCESS);
    (void)poll_states(begun.instance());
    ASSERT_EQ(run_frame(begun.handle()), XR_SUCCESS);
    EXPECT_EQ(poll_states(begun.instance()).back(), XR_SESSION_STATE_STOPPING);
  }
  ScopedScenario scenario("[session]\nstop_after_frames = 3\n");
  ScopedEnv exit_after("MESEN_SIMXR_EXIT_AFTER_FRAMES", "2");
  const BegunSession begun;
  ASSERT_TRUE(begun.ok());
  ASSERT_EQ(run_frame(begun.handle()), XR_SUCCESS);
  (void)poll_states(begun.instance());
  ASSERT_EQ(run_frame(begun.handle()), XR_SUCCESS);
  EXPECT_EQ(poll_states(begun.instance()).back(), XR_SESSION_STATE_STOPPING);
}

TEST(SimxrScenario, SessionLossSendsLossPendingThenSessionLost) {
  // 100 Hz: frame 9 is displayed at 90 ms, frame 10 at 100 ms, the first from 95 ms on.
  ScopedScenario scenario("[display]\nrate_hz = 100\n[session]\nlose_at_s = 0.095\n");
  Client client;
  ASSERT_EQ(client.create_result, XR_SUCCESS);
  {
    Session session(client);
    ASSERT_EQ(session.create_result, XR_SUCCESS);
    const XrSpace view = reference_space(session.session, XR_REFERENCE_SPACE_TYPE_VIEW);
    const XrSpace stage = reference_space(session.session, XR_REFERENCE_SPACE_TYPE_STAGE);
    ASSERT_EQ(begin_stereo(session.session), XR_SUCCESS);
    XrFrameState frame{XR_TYPE_FRAME_STATE};
    for (int i = 0; i < 9; ++i) ASSERT_EQ(run_frame(session.session, &frame), XR_SUCCESS) << "frame " << i + 1;
    (void)poll_states(client.instance);
    EXPECT_EQ(xrWaitFrame(session.session, nullptr, &frame), XR_ERROR_SESSION_LOST);
    EXPECT_EQ(poll_states(client.instance), States{XR_SESSION_STATE_LOSS_PENDING});
    // From now on the session's calls say it is lost (spec §9.3); destroying it still works.
    EXPECT_EQ(xrWaitFrame(session.session, nullptr, &frame), XR_ERROR_SESSION_LOST);
    EXPECT_EQ(xrBeginFrame(session.session, nullptr), XR_ERROR_SESSION_LOST);
    XrFrameEndInfo end{XR_TYPE_FRAME_END_INFO};
    end.displayTime = frame.predictedDisplayTime;
    end.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
    EXPECT_EQ(xrEndFrame(session.session, &end), XR_ERROR_SESSION_LOST);
    std::vector<XrView> eyes;
    EXPECT_EQ(locate_views(session.session, stage, frame.predictedDisplayTime, eyes), XR_ERROR_SESSION_LOST);
    XrSpaceLocation location{XR_TYPE_SPACE_LOCATION};
    EXPECT_EQ(xrLocateSpace(view, stage, frame.predictedDisplayTime, &location), XR_ERROR_SESSION_LOST);
    XrReferenceSpaceCreateInfo info{XR_TYPE_REFERENCE_SPACE_CREATE_INFO};
    info.referenceSpaceType = XR_REFERENCE_SPACE_TYPE_LOCAL;
    info.poseInReferenceSpace = {{0, 0, 0, 1}, {0, 0, 0}};
    XrSpace space = XR_NULL_HANDLE;
    EXPECT_EQ(xrCreateReferenceSpace(session.session, &info, &space), XR_ERROR_SESSION_LOST);
    EXPECT_EQ(xrRequestExitSession(session.session), XR_ERROR_SESSION_LOST);
    EXPECT_EQ(xrEndSession(session.session), XR_ERROR_SESSION_LOST);
  }
  // A new session (the app recovering) is not lost again, and runs past 95 ms.
  Session again(client);
  ASSERT_EQ(again.create_result, XR_SUCCESS);
  ASSERT_EQ(begin_stereo(again.session), XR_SUCCESS);
  for (int i = 0; i < 20; ++i) ASSERT_EQ(run_frame(again.session), XR_SUCCESS) << "frame " << i + 1;
}

TEST(SimxrScenario, RealClockFollowsMonotonicTime) {
  ScopedScenario scenario("clock = \"real\"\n[display]\nrate_hz = 90\n");
  const BegunSession begun;
  ASSERT_TRUE(begun.ok());
  constexpr XrDuration period = 11'111'111;
  XrTime previous = 0;
  for (int i = 0; i < 5; ++i) {
    const XrTime before = monotonic_ns();
    XrFrameState frame{XR_TYPE_FRAME_STATE};
    ASSERT_EQ(run_frame(begun.handle(), &frame), XR_SUCCESS);
    const XrTime after = monotonic_ns();
    // Displayed one period after the boundary the wait returned at: after the call began, and
    // at most a period after it returned; strictly later than the frame before.
    EXPECT_GT(frame.predictedDisplayTime, before) << "frame " << i;
    EXPECT_LE(frame.predictedDisplayTime, after + period) << "frame " << i;
    EXPECT_GE(frame.predictedDisplayTime - previous, period) << "frame " << i;
    previous = frame.predictedDisplayTime;
  }
}

TEST(SimxrScenario, BadScenarioMakesCreateInstanceFail) {
  ScopedScenario scenario("[display]\nrate_hz = 0\n");
  Client client;
  EXPECT_EQ(client.create_result, XR_ERROR_RUNTIME_FAILURE);
  ScopedEnv missing("MESEN_SIMXR_SCENARIO", "/nonexistent/scenario.toml");
  Client again;
  EXPECT_EQ(again.create_result, XR_ERROR_RUNTIME_FAILURE);
}

}  // namespace
}  // namespace mesen::simxr::test
