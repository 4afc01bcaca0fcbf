// XR_EXT_eye_gaze_interaction: offered, but the default scenario has no eye tracking, so the
// system property says no and the gaze action stays inactive.
#include <algorithm>
#include <string>

#include "input_client.hpp"

namespace mesen::simxr::test {
namespace {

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
  const EyeGazeSession ready(eye_gaze_extensions);
  ASSERT_TRUE(ready.attached());
  const EyeGazeAction& gaze = ready.actions;
  XrSystemEyeGazeInteractionPropertiesEXT gaze_props{XR_TYPE_SYSTEM_EYE_GAZE_INTERACTION_PROPERTIES_EXT};
  gaze_props.supportsEyeGazeInteraction = XR_TRUE;  // so a runtime that leaves it alone fails
  XrSystemProperties props{XR_TYPE_SYSTEM_PROPERTIES, &gaze_props};
  ASSERT_EQ(xrGetSystemProperties(ready.instance(), ready.client.system, &props), XR_SUCCESS);
  EXPECT_FALSE(gaze_props.supportsEyeGazeInteraction);

  XrInteractionProfileState state{XR_TYPE_INTERACTION_PROFILE_STATE};
  ASSERT_EQ(xrGetCurrentInteractionProfile(ready.handle(), gaze.eyes, &state), XR_SUCCESS);
  EXPECT_EQ(state.interactionProfile, XR_NULL_PATH);
  ASSERT_EQ(sync(ready.handle(), gaze.set), XR_SUCCESS);
  EXPECT_FALSE(pose_state(ready.handle(), gaze.pose).isActive);
}

}  // namespace
}  // namespace mesen::simxr::test
