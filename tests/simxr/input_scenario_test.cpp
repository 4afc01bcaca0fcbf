// The input system driven by a scenario file (MESEN_SIMXR_SCENARIO): a scripted trigger press,
// a tracker that drops out and comes back, eye gaze switched on.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "input_client.hpp"
#include "scenario.hpp"

namespace mesen::simxr::test {
namespace {

// Points MESEN_SIMXR_SCENARIO at a file with this text for the test's life.
struct ScenarioFile {
  explicit ScenarioFile(const std::string& text) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path = std::filesystem::path(::testing::TempDir()) /
           ("simxr_input_" + std::string(info->test_suite_name()) + "_" + info->name() + ".toml");
    std::ofstream(path) << text;
    EXPECT_EQ(setenv("MESEN_SIMXR_SCENARIO", path.c_str(), 1), 0);
  }
  ~ScenarioFile() {
    unsetenv("MESEN_SIMXR_SCENARIO");
    std::filesystem::remove(path);
  }
  std::filesystem::path path;
};

const std::vector<const char*> tracker_extensions{XR_MND_HEADLESS_EXTENSION_NAME,
                                                  XR_HTCX_VIVE_TRACKER_INTERACTION_EXTENSION_NAME};

// At 90 Hz on the virtual clock, frame n ends at t = n / 90 s.
TEST(SimxrInputScenario, ScriptedTriggerPressIsOneRisingAndOneFallingEdge) {
  const ScenarioFile file(R"(
[[events]]
t_s = 0.05
kind = "press"
device = "right_controller"
component = "trigger/click"
duration_s = 0.05
)");
  ReadySession ready;
  ASSERT_TRUE(ready.focused);
  const HelloXrActions a(ready.instance());
  ASSERT_EQ(a.suggest_vive(ready.instance()), XR_SUCCESS);
  ASSERT_EQ(attach(ready.handle(), {a.set}), XR_SUCCESS);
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
  const ScenarioFile file(R"(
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
    const auto info = get_info(pose);
    XrActionStatePose state{XR_TYPE_ACTION_STATE_POSE};
    EXPECT_EQ(xrGetActionStatePose(ready.handle(), &info, &state), XR_SUCCESS);
    return state.isActive == XR_TRUE;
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
  const ScenarioFile file(R"(
eye_gaze = true

[devices.hmd]
motion = "still"
position = [0.0, 1.5, 0.0]
pitch_deg = -10
)");
  ReadySession ready({XR_MND_HEADLESS_EXTENSION_NAME, XR_EXT_EYE_GAZE_INTERACTION_EXTENSION_NAME});
  ASSERT_TRUE(ready.focused);
  XrSystemEyeGazeInteractionPropertiesEXT gaze{XR_TYPE_SYSTEM_EYE_GAZE_INTERACTION_PROPERTIES_EXT};
  XrSystemProperties props{XR_TYPE_SYSTEM_PROPERTIES, &gaze};
  ASSERT_EQ(xrGetSystemProperties(ready.instance(), ready.client.system, &props), XR_SUCCESS);
  EXPECT_TRUE(gaze.supportsEyeGazeInteraction);

  const XrPath eyes = path(ready.instance(), "/user/eyes_ext");
  const XrActionSet set = make_action_set(ready.instance(), "gaze", "Gaze");
  const XrAction gaze_pose = make_action(set, "gaze_pose", XR_ACTION_TYPE_POSE_INPUT, {eyes});
  ASSERT_EQ(suggest(ready.instance(), "/interaction_profiles/ext/eye_gaze_interaction",
                    {{gaze_pose, "/user/eyes_ext/input/gaze_ext/pose"}}),
            XR_SUCCESS);
  ASSERT_EQ(attach(ready.handle(), {set}), XR_SUCCESS);
  XrInteractionProfileState state{XR_TYPE_INTERACTION_PROFILE_STATE};
  ASSERT_EQ(xrGetCurrentInteractionProfile(ready.handle(), eyes, &state), XR_SUCCESS);
  EXPECT_EQ(path_string(ready.instance(), state.interactionProfile), "/interaction_profiles/ext/eye_gaze_interaction");
  ASSERT_EQ(sync(ready.handle(), set), XR_SUCCESS);

  XrReferenceSpaceCreateInfo stage_info{XR_TYPE_REFERENCE_SPACE_CREATE_INFO};
  stage_info.referenceSpaceType = XR_REFERENCE_SPACE_TYPE_STAGE;
  stage_info.poseInReferenceSpace = {{0, 0, 0, 1}, {0, 0, 0}};
  XrSpace stage = XR_NULL_HANDLE;
  ASSERT_EQ(xrCreateReferenceSpace(ready.handle(), &stage_info, &stage), XR_SUCCESS);
  XrActionSpaceCreateInfo info{XR_TYPE_ACTION_SPACE_CREATE_INFO};
  info.action = gaze_pose;
  info.poseInActionSpace = {{0, 0, 0, 1}, {0, 0, 0}};
  XrSpace gaze_space = XR_NULL_HANDLE;
  ASSERT_EQ(xrCreateActionSpace(ready.handle(), &info, &gaze_space), XR_SUCCESS);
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
  const ScenarioFile file(R"(
[session]
lose_at_s = 0.03
)");
  ReadySession ready;
  ASSERT_TRUE(ready.focused);
  const HelloXrActions a(ready.instance());
  ASSERT_EQ(a.suggest_vive(ready.instance()), XR_SUCCESS);
  ASSERT_EQ(attach(ready.handle(), {a.set}), XR_SUCCESS);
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
