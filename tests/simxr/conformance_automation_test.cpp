// XR_EXT_conformance_automation: scripted input seen through the action system (edges,
// combination of sources, devices switched off, scripted locations).
#include <algorithm>

#include "input_client.hpp"

namespace mesen::simxr::test {
namespace {

const std::vector<const char*> extensions{XR_MND_HEADLESS_EXTENSION_NAME, XR_EXT_CONFORMANCE_AUTOMATION_EXTENSION_NAME};

struct Automation {
  explicit Automation(XrInstance instance)
      : active(function<PFN_xrSetInputDeviceActiveEXT>(instance, "xrSetInputDeviceActiveEXT")),
        set_bool(function<PFN_xrSetInputDeviceStateBoolEXT>(instance, "xrSetInputDeviceStateBoolEXT")),
        set_float(function<PFN_xrSetInputDeviceStateFloatEXT>(instance, "xrSetInputDeviceStateFloatEXT")),
        set_vector2f(function<PFN_xrSetInputDeviceStateVector2fEXT>(instance, "xrSetInputDeviceStateVector2fEXT")),
        set_location(function<PFN_xrSetInputDeviceLocationEXT>(instance, "xrSetInputDeviceLocationEXT")) {}
  PFN_xrSetInputDeviceActiveEXT active;
  PFN_xrSetInputDeviceStateBoolEXT set_bool;
  PFN_xrSetInputDeviceStateFloatEXT set_float;
  PFN_xrSetInputDeviceStateVector2fEXT set_vector2f;
  PFN_xrSetInputDeviceLocationEXT set_location;
};

TEST(SimxrConformanceAutomation, FunctionsNeedTheExtension) {
  Client client;
  ASSERT_EQ(client.create_result, XR_SUCCESS);
  PFN_xrVoidFunction f = nullptr;
  EXPECT_EQ(xrGetInstanceProcAddr(client.instance, "xrSetInputDeviceStateBoolEXT", &f), XR_ERROR_FUNCTION_UNSUPPORTED);
  EXPECT_EQ(f, nullptr);
}

TEST(SimxrConformanceAutomation, ScriptedPressIsSeenOnceAsAChange) {
  const ViveSession ready(extensions);
  ASSERT_TRUE(ready.attached());
  const Automation automation(ready.instance());
  const HelloXrActions& a = ready.actions;
  ASSERT_EQ(sync(ready.handle(), a.set), XR_SUCCESS);
  EXPECT_FALSE(boolean_state(ready.handle(), a.quit).currentState);

  const XrPath menu = path(ready.instance(), "/user/hand/left/input/menu/click");
  ASSERT_EQ(automation.set_bool(ready.handle(), a.left, menu, XR_TRUE), XR_SUCCESS);
  EXPECT_FALSE(boolean_state(ready.handle(), a.quit).currentState);  // states change at xrSyncActions only
  ASSERT_EQ(run_frame(ready.handle()), XR_SUCCESS);
  ASSERT_EQ(sync(ready.handle(), a.set), XR_SUCCESS);
  const XrActionStateBoolean pressed = boolean_state(ready.handle(), a.quit);
  EXPECT_TRUE(pressed.isActive);
  EXPECT_TRUE(pressed.currentState);
  EXPECT_TRUE(pressed.changedSinceLastSync);
  EXPECT_GT(pressed.lastChangeTime, 0);
  EXPECT_TRUE(boolean_state(ready.handle(), a.quit, a.left).currentState);
  EXPECT_FALSE(boolean_state(ready.handle(), a.quit, a.right).currentState);  // the other hand
  // Held: still pressed, no longer a change, same change time.
  ASSERT_EQ(sync(ready.handle(), a.set), XR_SUCCESS);
  const XrActionStateBoolean held = boolean_state(ready.handle(), a.quit);
  EXPECT_TRUE(held.currentState);
  EXPECT_FALSE(held.changedSinceLastSync);
  EXPECT_EQ(held.lastChangeTime, pressed.lastChangeTime);
  // The grab action reads the trigger's click as a float: 0 until pressed.
  ASSERT_EQ(automation.set_bool(ready.handle(), a.right, path(ready.instance(), "/user/hand/right/input/trigger/click"),
                                XR_TRUE),
            XR_SUCCESS);
  ASSERT_EQ(sync(ready.handle(), a.set), XR_SUCCESS);
  EXPECT_FLOAT_EQ(float_state(ready.handle(), a.grab, a.right).currentState, 1.0f);
  EXPECT_FLOAT_EQ(float_state(ready.handle(), a.grab, a.left).currentState, 0.0f);

  EXPECT_EQ(automation.set_bool(ready.handle(), a.left, path(ready.instance(), "/user/hand/right/input/menu/click"),
                                XR_TRUE),
            XR_ERROR_PATH_UNSUPPORTED);  // a source of another device
}

TEST(SimxrConformanceAutomation, SourcesCombineByLargestMagnitude) {
  ReadySession ready(extensions);
  ASSERT_TRUE(ready.focused);
  const Automation automation(ready.instance());
  const XrPath left = path(ready.instance(), "/user/hand/left");
  const XrPath right = path(ready.instance(), "/user/hand/right");
  const XrActionSet set = make_action_set(ready.instance(), "drive", "Drive");
  const XrAction throttle = make_action(set, "throttle", XR_ACTION_TYPE_FLOAT_INPUT, {left, right});
  const XrAction steer = make_action(set, "steer", XR_ACTION_TYPE_VECTOR2F_INPUT, {});
  const XrAction fire = make_action(set, "fire", XR_ACTION_TYPE_BOOLEAN_INPUT, {});
  ASSERT_EQ(suggest(ready.instance(), "/interaction_profiles/htc/vive_controller",
                    {{throttle, "/user/hand/left/input/trigger/value"},
                     {throttle, "/user/hand/right/input/trackpad/x"},
                     {steer, "/user/hand/left/input/trackpad"},
                     {fire, "/user/hand/right/input/trigger"}}),  // the short form: click for a boolean
            XR_SUCCESS);
  ASSERT_EQ(attach(ready.handle(), {set}), XR_SUCCESS);
  const XrSession s = ready.handle();
  ASSERT_EQ(automation.set_float(s, left, path(ready.instance(), "/user/hand/left/input/trigger/value"), 0.3f), XR_SUCCESS);
  ASSERT_EQ(automation.set_float(s, right, path(ready.instance(), "/user/hand/right/input/trackpad/x"), -0.7f), XR_SUCCESS);
  ASSERT_EQ(automation.set_vector2f(s, left, path(ready.instance(), "/user/hand/left/input/trackpad"), {0.25f, -0.5f}),
            XR_SUCCESS);
  ASSERT_EQ(automation.set_bool(s, right, path(ready.instance(), "/user/hand/right/input/trigger/click"), XR_TRUE),
            XR_SUCCESS);
  ASSERT_EQ(sync(s, set), XR_SUCCESS);
  EXPECT_FLOAT_EQ(float_state(s, throttle).currentState, -0.7f);  // |−0.7| > |0.3|
  EXPECT_FLOAT_EQ(float_state(s, throttle, left).currentState, 0.3f);
  EXPECT_FLOAT_EQ(float_state(s, throttle, right).currentState, -0.7f);
  const auto steer_info = get_info(steer);
  XrActionStateVector2f vector{XR_TYPE_ACTION_STATE_VECTOR2F};
  ASSERT_EQ(xrGetActionStateVector2f(s, &steer_info, &vector), XR_SUCCESS);
  EXPECT_TRUE(vector.isActive);
  EXPECT_FLOAT_EQ(vector.currentState.x, 0.25f);
  EXPECT_FLOAT_EQ(vector.currentState.y, -0.5f);
  EXPECT_TRUE(boolean_state(s, fire).currentState);
}

TEST(SimxrConformanceAutomation, SwitchedOffDeviceLosesItsProfile) {
  const ViveSession ready(extensions);
  ASSERT_TRUE(ready.attached());
  const Automation automation(ready.instance());
  const HelloXrActions& a = ready.actions;
  (void)poll_event_types(ready.instance());
  const XrPath vive = path(ready.instance(), "/interaction_profiles/htc/vive_controller");
  ASSERT_EQ(automation.active(ready.handle(), vive, a.left, XR_FALSE), XR_SUCCESS);
  const auto events = poll_event_types(ready.instance());
  EXPECT_EQ(std::count(events.begin(), events.end(), XR_TYPE_EVENT_DATA_INTERACTION_PROFILE_CHANGED), 1);
  XrInteractionProfileState state{XR_TYPE_INTERACTION_PROFILE_STATE};
  ASSERT_EQ(xrGetCurrentInteractionProfile(ready.handle(), a.left, &state), XR_SUCCESS);
  EXPECT_EQ(state.interactionProfile, XR_NULL_PATH);
  ASSERT_EQ(sync(ready.handle(), a.set), XR_SUCCESS);
  EXPECT_FALSE(boolean_state(ready.handle(), a.quit, a.left).isActive);
  EXPECT_TRUE(boolean_state(ready.handle(), a.quit, a.right).isActive);
  // Back on: the Vive profile again.
  ASSERT_EQ(automation.active(ready.handle(), vive, a.left, XR_TRUE), XR_SUCCESS);
  ASSERT_EQ(xrGetCurrentInteractionProfile(ready.handle(), a.left, &state), XR_SUCCESS);
  EXPECT_EQ(state.interactionProfile, vive);
  EXPECT_EQ(automation.active(ready.handle(), path(ready.instance(), "/interaction_profiles/acme/glove"), a.left, XR_TRUE),
            XR_ERROR_PATH_UNSUPPORTED);
}

TEST(SimxrConformanceAutomation, ScriptedLocationMovesTheGrip) {
  const ViveSession ready(extensions);
  ASSERT_TRUE(ready.attached());
  const Automation automation(ready.instance());
  const HelloXrActions& a = ready.actions;
  const XrSpace stage = reference_space(ready.handle(), XR_REFERENCE_SPACE_TYPE_STAGE);
  const XrSpace grip = action_space(ready.handle(), a.pose, a.right);
  for (const XrSpace made : {stage, grip}) ASSERT_NE(made, XR_NULL_HANDLE);
  const XrPosef stage_from_grip{{0, 0, 0, 1}, {1.0f, 2.0f, 3.0f}};
  ASSERT_EQ(automation.set_location(ready.handle(), a.right, path(ready.instance(), "/user/hand/right/input/grip/pose"),
                                    stage, stage_from_grip),
            XR_SUCCESS);
  ASSERT_EQ(sync(ready.handle(), a.set), XR_SUCCESS);
  XrSpaceLocation location{XR_TYPE_SPACE_LOCATION};
  ASSERT_EQ(xrLocateSpace(grip, stage, ready.last_frame.predictedDisplayTime, &location), XR_SUCCESS);
  EXPECT_TRUE(location.locationFlags & XR_SPACE_LOCATION_POSITION_VALID_BIT);
  EXPECT_FLOAT_EQ(location.pose.position.x, 1.0f);
  EXPECT_FLOAT_EQ(location.pose.position.y, 2.0f);
  EXPECT_FLOAT_EQ(location.pose.position.z, 3.0f);
  const XrPosef not_unit{{0, 0, 0, 2}, {0, 0, 0}};
  EXPECT_EQ(automation.set_location(ready.handle(), a.right, path(ready.instance(), "/user/hand/right/input/grip/pose"),
                                    stage, not_unit),
            XR_ERROR_POSE_INVALID);
}

}  // namespace
}  // namespace mesen::simxr::test
