// The input system driven by a scenario file (MESEN_SIMXR_SCENARIO): a scripted trigger press,
// a tracker that drops out and comes back, eye gaze switched on.
#include <cmath>

#include "input_client.hpp"
#include "scoped_env.hpp"

namespace mesen::simxr::test {
namespace {

// At 90 Hz on the virtual clock, frame n ends at t = n / 90 s.
TEST(SimxrInputScenario, ScriptedTriggerPressIsOneRisingAndOneFallingEdge) {
  const ScopedScenario scenario(R"(
[[events]]
t_s = 0.05
kind = "press"
device = "right_controller"
component = "trigger/click"
duration_s = 0.05
)");
  const ViveSession ready;
  ASSERT_TRUE(ready.attached());
  const HelloXrActions& a = ready.actions;
  int rising = 0, falling = 0, frames_pressed = 0;
  for (int frame = 0; frame < 20; ++frame) {
    ASSERT_EQ(run_frame(ready.handle()), XR_SUCCESS);
    ASSERT_EQ(sync(ready.handle(), a.set), XR_SUCCESS);
    const XrActionStateFloat grab = float_state(ready.handle(), a.grab, a.right);
    ASSERT_TRUE(grab.isActive);
    if (grab.changedSinceLastSync) (grab.currentState > 0.5f ? rising : falling) += 1;
    if (grab.currentState > 0.5f) frames_pressed += 1;
    EXPECT_FLOAT_EQ(float_state(ready.handle(), a.grab, a.left).currentState, 0.0f);
  }
  EXPECT_EQ(rising, 1);
  EXPECT_EQ(falling, 1);
  // Held from 0.05 s for 0.05 s: the syncs at 5/90 … 9/90 s (4 or 5 of them at the edges).
  EXPECT_GE(frames_pressed, 4);
  EXPECT_LE(frames_pressed, 5);
}

TEST(SimxrInputScenario, TrackerDropoutChangesTheProfileAndReconnects) {
  const ScopedScenario scenario(R"(
[[trackers]]
role = "waist"
serial = "TRK-WAIST"
motion = "still"
position = [0.0, 0.9, 0.0]

[[events]]
t_s = 0.05
kind = "disconnect"
device = "waist"

[[events]]
t_s = 0.1
kind = "reconnect"
device = "waist"
)");
  ReadySession ready(tracker_extensions);
  ASSERT_TRUE(ready.focused);
  const XrPath waist = path(ready.instance(), "/user/vive_tracker_htcx/role/waist");
  const XrActionSet set = make_action_set(ready.instance(), "body", "Body");
  const XrAction pose = make_action(set, "waist_pose", XR_ACTION_TYPE_POSE_INPUT, {waist});
  ASSERT_EQ(suggest(ready.instance(), "/interaction_profiles/htc/vive_tracker_htcx",
                    {{pose, "/user/vive_tracker_htcx/role/waist/input/grip/pose"}}),
            XR_SUCCESS);
  ASSERT_EQ(attach(ready.handle(), {set}), XR_SUCCESS);
  (void)poll_event_types(ready.instance());
  const auto profile = [&] {
    XrInteractionProfileState state{XR_TYPE_INTERACTION_PROFILE_STATE};
    EXPECT_EQ(xrGetCurrentInteractionProfile(ready.handle(), waist, &state), XR_SUCCESS);
    return state.interactionProfile;
  };
  const auto pose_active = [&] {
    EXPECT_EQ(sync(ready.handle(), set), XR_SUCCESS);
    return pose_state(ready.handle(), pose).isActive == XR_TRUE;
  };
  const XrPath tracker_profile = path(ready.instance(), "/interaction_profiles/htc/vive_tracker_htcx");
  EXPECT_EQ(profile(), tracker_profile);
  EXPECT_TRUE(pose_active());

  for (int frame = 2; frame <= 5; ++frame) ASSERT_EQ(run_frame(ready.handle()), XR_SUCCESS);  // t = 5/90 s
  auto events = poll_event_types(ready.instance());
  EXPECT_EQ(events, std::vector<XrStructureType>{XR_TYPE_EVENT_DATA_INTERACTION_PROFILE_CHANGED});
  EXPECT_EQ(profile(), XR_NULL_PATH);
  EXPECT_FALSE(pose_active());

  // 9 periods of 11 111 111 ns fall 1 ns short of 0.1 s: frame 10 is the first after it.
  for (int frame = 6; frame <= 10; ++frame) ASSERT_EQ(run_frame(ready.handle()), XR_SUCCESS);
  events = poll_event_types(ready.instance());
  EXPECT_EQ(events, (std::vector<XrStructureType>{XR_TYPE_EVENT_DATA_VIVE_TRACKER_CONNECTED_HTCX,
                                                   XR_TYPE_EVENT_DATA_INTERACTION_PROFILE_CHANGED}));
  EXPECT_EQ(profile(), tracker_profile);
  EXPECT_TRUE(pose_active());
}

TEST(SimxrInputScenario, EyeGazeFollowsTheScenario) {
  const ScopedScenario scenario(R"(
eye_gaze = true

[devices.hmd]
motion = "still"
position = [0.0, 1.5, 0.0]
pitch_deg = -10
)");
  const EyeGazeSession ready(eye_gaze_extensions);
  ASSERT_TRUE(ready.attached());
  const EyeGazeAction& gaze = ready.actions;
  XrSystemEyeGazeInteractionPropertiesEXT gaze_props{XR_TYPE_SYSTEM_EYE_GAZE_INTERACTION_PROPERTIES_EXT};
  XrSystemProperties props{XR_TYPE_SYSTEM_PROPERTIES, &gaze_props};
  ASSERT_EQ(xrGetSystemProperties(ready.instance(), ready.client.system, &props), XR_SUCCESS);
  EXPECT_TRUE(gaze_props.supportsEyeGazeInteraction);

  XrInteractionProfileState state{XR_TYPE_INTERACTION_PROFILE_STATE};
  ASSERT_EQ(xrGetCurrentInteractionProfile(ready.handle(), gaze.eyes, &state), XR_SUCCESS);
  EXPECT_EQ(path_string(ready.instance(), state.interactionProfile), "/interaction_profiles/ext/eye_gaze_interaction");
  ASSERT_EQ(sync(ready.handle(), gaze.set), XR_SUCCESS);

  const XrSpace stage = reference_space(ready.handle(), XR_REFERENCE_SPACE_TYPE_STAGE);
  const XrSpace gaze_space = action_space(ready.handle(), gaze.pose);
  for (const XrSpace made : {stage, gaze_space}) ASSERT_NE(made, XR_NULL_HANDLE);
  XrSpaceLocation location{XR_TYPE_SPACE_LOCATION};
  ASSERT_EQ(xrLocateSpace(gaze_space, stage, ready.last_frame.predictedDisplayTime, &location), XR_SUCCESS);
  EXPECT_TRUE(location.locationFlags & XR_SPACE_LOCATION_ORIENTATION_TRACKED_BIT);
  // The gaze looks where the still head looks: from 1.5 m up, pitched 10° down.
  EXPECT_NEAR(location.pose.position.y, 1.5f, 1e-4f);
  const XrQuaternionf q = location.pose.orientation;
  const float forward_y = -2.0f * (q.y * q.z - q.w * q.x);  // y of -Z rotated by q
  EXPECT_NEAR(forward_y, -std::sin(10.0f * 3.14159265f / 180.0f), 1e-3f);
}


TEST(SimxrInputScenario, LostSessionGetsNoInput) {
  const ScopedScenario scenario(R"(
[session]
lose_at_s = 0.03
)");
  const ViveSession ready;
  ASSERT_TRUE(ready.attached());
  const HelloXrActions& a = ready.actions;
  ASSERT_EQ(sync(ready.handle(), a.set), XR_SUCCESS);
  XrResult frame = XR_SUCCESS;
  for (int i = 0; i < 10 && frame == XR_SUCCESS; ++i) frame = run_frame(ready.handle());
  ASSERT_EQ(frame, XR_ERROR_SESSION_LOST);
  EXPECT_EQ(sync(ready.handle(), a.set), XR_ERROR_SESSION_LOST);
  const auto quit = get_info(a.quit);
  XrActionStateBoolean state{XR_TYPE_ACTION_STATE_BOOLEAN};
  EXPECT_EQ(xrGetActionStateBoolean(ready.handle(), &quit, &state), XR_ERROR_SESSION_LOST);
}

}  // namespace
}  // namespace mesen::simxr::test
