// XR_EXT_eye_gaze_interaction: offered, but the default scenario has no eye tracking, so the
// system property says no and the gaze action stays inactive.
#include <algorithm>
#include <string>

#include "input_client.hpp"

namespace mesen::simxr::test {
namespace {

const std::vector<const char*> extensions{XR_MND_HEADLESS_EXTENSION_NAME, XR_EXT_EYE_GAZE_INTERACTION_EXTENSION_NAME};

TEST(SimxrEyeGaze, InputExtensionsAreOffered) {
  use_sim_runtime();
  uint32_t count = 0;
  ASSERT_EQ(xrEnumerateInstanceExtensionProperties(nullptr, 0, &count, nullptr), XR_SUCCESS);
  std::vector<XrExtensionProperties> props(count, {XR_TYPE_EXTENSION_PROPERTIES});
  ASSERT_EQ(xrEnumerateInstanceExtensionProperties(nullptr, count, &count, props.data()), XR_SUCCESS);
  for (const std::string name : {XR_EXT_EYE_GAZE_INTERACTION_EXTENSION_NAME, XR_HTCX_VIVE_TRACKER_INTERACTION_EXTENSION_NAME,
                                 XR_EXT_CONFORMANCE_AUTOMATION_EXTENSION_NAME})
    EXPECT_TRUE(std::any_of(props.begin(), props.end(), [&](const auto& p) { return name == p.extensionName; })) << name;
}

TEST(SimxrEyeGaze, OffByDefault) {
  ReadySession ready(extensions);
  ASSERT_TRUE(ready.focused);
  XrSystemEyeGazeInteractionPropertiesEXT gaze{XR_TYPE_SYSTEM_EYE_GAZE_INTERACTION_PROPERTIES_EXT};
  gaze.supportsEyeGazeInteraction = XR_TRUE;
  XrSystemProperties props{XR_TYPE_SYSTEM_PROPERTIES, &gaze};
  ASSERT_EQ(xrGetSystemProperties(ready.instance(), ready.client.system, &props), XR_SUCCESS);
  EXPECT_FALSE(gaze.supportsEyeGazeInteraction);

  const XrPath eyes = path(ready.instance(), "/user/eyes_ext");
  const XrActionSet set = make_action_set(ready.instance(), "gaze", "Gaze");
  const XrAction gaze_pose = make_action(set, "gaze_pose", XR_ACTION_TYPE_POSE_INPUT, {eyes});
  ASSERT_EQ(suggest(ready.instance(), "/interaction_profiles/ext/eye_gaze_interaction",
                    {{gaze_pose, "/user/eyes_ext/input/gaze_ext/pose"}}),
            XR_SUCCESS);
  ASSERT_EQ(attach(ready.handle(), {set}), XR_SUCCESS);
  XrInteractionProfileState state{XR_TYPE_INTERACTION_PROFILE_STATE};
  ASSERT_EQ(xrGetCurrentInteractionProfile(ready.handle(), eyes, &state), XR_SUCCESS);
  EXPECT_EQ(state.interactionProfile, XR_NULL_PATH);
  ASSERT_EQ(sync(ready.handle(), set), XR_SUCCESS);
  const auto info = get_info(gaze_pose);
  XrActionStatePose pose{XR_TYPE_ACTION_STATE_POSE};
  ASSERT_EQ(xrGetActionStatePose(ready.handle(), &info, &pose), XR_SUCCESS);
  EXPECT_FALSE(pose.isActive);
}

}  // namespace
}  // namespace mesen::simxr::test
