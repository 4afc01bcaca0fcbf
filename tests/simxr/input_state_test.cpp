// xrSyncActions, action states, action spaces, haptics and input-source introspection through
// the real loader, with the scenario's defaults (still controllers, nothing pressed).
#include <cmath>
#include <numbers>

#include "input_client.hpp"
#include "scenario.hpp"

namespace mesen::simxr::test {
namespace {

constexpr float tolerance = 1e-5f;

TEST(SimxrInputState, WrongOrderTypeAndPathReturnTheSpecErrors) {
  ReadySession ready;
  ASSERT_TRUE(ready.focused);
  const HelloXrActions a(ready.instance());
  ASSERT_EQ(a.suggest_vive(ready.instance()), XR_SUCCESS);
  const auto quit = get_info(a.quit);
  XrActionStateBoolean boolean{XR_TYPE_ACTION_STATE_BOOLEAN};
  EXPECT_EQ(xrGetActionStateBoolean(ready.handle(), &quit, &boolean), XR_ERROR_ACTIONSET_NOT_ATTACHED);
  EXPECT_EQ(sync(ready.handle(), a.set), XR_ERROR_ACTIONSET_NOT_ATTACHED);
  ASSERT_EQ(attach(ready.handle(), {a.set}), XR_SUCCESS);

  XrActionStateFloat number{XR_TYPE_ACTION_STATE_FLOAT};
  EXPECT_EQ(xrGetActionStateFloat(ready.handle(), &quit, &number), XR_ERROR_ACTION_TYPE_MISMATCH);
  const XrPath head = path(ready.instance(), "/user/head");
  const auto quit_head = get_info(a.quit, head);
  EXPECT_EQ(xrGetActionStateBoolean(ready.handle(), &quit_head, &boolean), XR_ERROR_PATH_UNSUPPORTED);
  EXPECT_EQ(sync(ready.handle(), a.set, head), XR_ERROR_PATH_UNSUPPORTED);  // no action declared it
  XrActionStateBoolean wrong_type{XR_TYPE_ACTION_STATE_FLOAT};
  EXPECT_EQ(xrGetActionStateBoolean(ready.handle(), &quit, &wrong_type), XR_ERROR_VALIDATION_FAILURE);
  XrActionSpaceCreateInfo space_info{XR_TYPE_ACTION_SPACE_CREATE_INFO};
  space_info.action = a.quit;
  space_info.poseInActionSpace = {{0, 0, 0, 1}, {0, 0, 0}};
  XrSpace space = XR_NULL_HANDLE;
  EXPECT_EQ(xrCreateActionSpace(ready.handle(), &space_info, &space), XR_ERROR_ACTION_TYPE_MISMATCH);
  space_info.action = a.pose;
  space_info.subactionPath = head;
  EXPECT_EQ(xrCreateActionSpace(ready.handle(), &space_info, &space), XR_ERROR_PATH_UNSUPPORTED);
}

TEST(SimxrInputState, UnfocusedSessionGetsNoInput) {
  Client client;
  ASSERT_EQ(client.create_result, XR_SUCCESS);
  Session session(client);
  ASSERT_EQ(session.create_result, XR_SUCCESS);
  const HelloXrActions a(client.instance);
  ASSERT_EQ(a.suggest_vive(client.instance), XR_SUCCESS);
  ASSERT_EQ(attach(session.session, {a.set}), XR_SUCCESS);
  ASSERT_EQ(begin_stereo(session.session), XR_SUCCESS);  // READY, no frame yet: not FOCUSED
  EXPECT_EQ(sync(session.session, a.set), XR_SESSION_NOT_FOCUSED);
  EXPECT_FALSE(boolean_state(session.session, a.quit).isActive);
  ASSERT_EQ(run_frame(session.session), XR_SUCCESS);  // now FOCUSED
  EXPECT_EQ(sync(session.session, a.set), XR_SUCCESS);
  EXPECT_TRUE(boolean_state(session.session, a.quit).isActive);
}

TEST(SimxrInputState, ActiveOnlyForActiveSetsAndTheirSubactionPaths) {
  ReadySession ready;
  ASSERT_TRUE(ready.focused);
  const HelloXrActions a(ready.instance());
  const XrActionSet menu = make_action_set(ready.instance(), "menu", "Menu");
  const XrAction select = make_action(menu, "select", XR_ACTION_TYPE_BOOLEAN_INPUT, {});
  ASSERT_EQ(suggest(ready.instance(), "/interaction_profiles/htc/vive_controller",
                    {{a.quit, "/user/hand/left/input/menu/click"},
                     {a.quit, "/user/hand/right/input/menu/click"},
                     {select, "/user/hand/right/input/trigger/click"}}),
            XR_SUCCESS);
  ASSERT_EQ(attach(ready.handle(), {a.set, menu}), XR_SUCCESS);
  ASSERT_EQ(sync(ready.handle(), a.set), XR_SUCCESS);
  const XrActionStateBoolean quit = boolean_state(ready.handle(), a.quit);
  EXPECT_TRUE(quit.isActive);
  EXPECT_FALSE(quit.currentState);  // nothing pressed in the default scenario
  EXPECT_FALSE(quit.changedSinceLastSync);
  EXPECT_TRUE(boolean_state(ready.handle(), a.quit, a.right).isActive);
  EXPECT_FALSE(boolean_state(ready.handle(), select).isActive);  // its set was not synced

  ASSERT_EQ(sync(ready.handle(), a.set, a.left), XR_SUCCESS);
  EXPECT_TRUE(boolean_state(ready.handle(), a.quit, a.left).isActive);
  EXPECT_FALSE(boolean_state(ready.handle(), a.quit, a.right).isActive);
  // The grab action has no binding at all: never active.
  EXPECT_FALSE(float_state(ready.handle(), a.grab).isActive);
}

TEST(SimxrInputState, GripIsWhereTheScenarioSaysAndAimIsTiltedAhead) {
  ReadySession ready;
  ASSERT_TRUE(ready.focused);
  const HelloXrActions a(ready.instance());
  const XrAction aim = make_action(a.set, "aim_pose", XR_ACTION_TYPE_POSE_INPUT, {a.left, a.right});
  const XrAction unbound = make_action(a.set, "unbound_pose", XR_ACTION_TYPE_POSE_INPUT, {});
  ASSERT_EQ(suggest(ready.instance(), "/interaction_profiles/htc/vive_controller",
                    {{a.pose, "/user/hand/left/input/grip/pose"},
                     {a.pose, "/user/hand/right/input/grip/pose"},
                     {aim, "/user/hand/left/input/aim/pose"}}),
            XR_SUCCESS);
  ASSERT_EQ(attach(ready.handle(), {a.set}), XR_SUCCESS);
  const XrSpace stage = reference_space(ready.handle(), XR_REFERENCE_SPACE_TYPE_STAGE);
  const XrSpace left_grip = action_space(ready.handle(), a.pose, a.left);
  const XrSpace left_aim = action_space(ready.handle(), aim, a.left);
  const XrSpace nowhere = action_space(ready.handle(), unbound, XR_NULL_PATH);
  const XrTime time = ready.last_frame.predictedDisplayTime;

  // Before any sync no pose action is active, so no action space is located.
  XrSpaceLocation location{XR_TYPE_SPACE_LOCATION};
  ASSERT_EQ(xrLocateSpace(left_grip, stage, time, &location), XR_SUCCESS);
  EXPECT_EQ(location.locationFlags, 0u);

  ASSERT_EQ(sync(ready.handle(), a.set), XR_SUCCESS);
  XrActionStatePose pose_state{XR_TYPE_ACTION_STATE_POSE};
  const auto pose_info = get_info(a.pose, a.left);
  ASSERT_EQ(xrGetActionStatePose(ready.handle(), &pose_info, &pose_state), XR_SUCCESS);
  EXPECT_TRUE(pose_state.isActive);

  XrSpaceVelocity velocity{XR_TYPE_SPACE_VELOCITY};
  location = {XR_TYPE_SPACE_LOCATION, &velocity};
  ASSERT_EQ(xrLocateSpace(left_grip, stage, time, &location), XR_SUCCESS);
  const XrPosef expected = Scenario::defaults().pose("left_controller", 1.0 / 90.0).stage_from_device;
  EXPECT_NEAR(location.pose.position.x, expected.position.x, tolerance);
  EXPECT_NEAR(location.pose.position.y, expected.position.y, tolerance);
  EXPECT_NEAR(location.pose.position.z, expected.position.z, tolerance);
  EXPECT_TRUE(location.locationFlags & XR_SPACE_LOCATION_POSITION_TRACKED_BIT);
  EXPECT_TRUE(location.locationFlags & XR_SPACE_LOCATION_ORIENTATION_VALID_BIT);
  EXPECT_TRUE(velocity.velocityFlags & XR_SPACE_VELOCITY_LINEAR_VALID_BIT);

  // The aim in the grip's frame: 5 cm ahead (-Z), its forward pitched 15° down.
  ASSERT_EQ(xrLocateSpace(left_aim, left_grip, time, &location), XR_SUCCESS);
  EXPECT_NEAR(location.pose.position.z, -0.05f, tolerance);
  const XrQuaternionf q = location.pose.orientation;
  // -Z rotated by q: −(2(xz + wy), 2(yz − wx), 1 − 2(x² + y²)).
  const float forward_y = -2.0f * (q.y * q.z - q.w * q.x);
  EXPECT_NEAR(forward_y, -std::sin(15.0f * std::numbers::pi_v<float> / 180.0f), 1e-4f);

  ASSERT_EQ(xrLocateSpace(nowhere, stage, time, &location), XR_SUCCESS);
  EXPECT_EQ(location.locationFlags, 0u);
  EXPECT_EQ(velocity.velocityFlags, 0u);
  // The right grip has no aim binding: its aim space is not located.
  const XrSpace right_aim = action_space(ready.handle(), aim, a.right);
  ASSERT_EQ(xrLocateSpace(right_aim, stage, time, &location), XR_SUCCESS);
  EXPECT_EQ(location.locationFlags, 0u);
  EXPECT_EQ(xrDestroySpace(right_aim), XR_SUCCESS);  // the rest go with the session
}

// Views located in a grip space: where the head is seen from the controller, and nowhere while
// the grip is not located.
TEST(SimxrInputState, ViewsLocateInAnActionSpace) {
  const ViveSession ready;
  ASSERT_TRUE(ready.attached());
  const HelloXrActions& a = ready.actions;
  const XrSpace left_grip = action_space(ready.handle(), a.pose, a.left);
  const XrSpace view = reference_space(ready.handle(), XR_REFERENCE_SPACE_TYPE_VIEW);
  const XrTime time = ready.last_frame.predictedDisplayTime;
  std::vector<XrView> views;
  XrViewState state{XR_TYPE_VIEW_STATE};
  ASSERT_EQ(locate_views(ready.handle(), left_grip, time, views, &state), XR_SUCCESS);
  EXPECT_EQ(state.viewStateFlags, 0u);  // not synced yet: the grip is not located

  ASSERT_EQ(sync(ready.handle(), a.set), XR_SUCCESS);
  ASSERT_EQ(locate_views(ready.handle(), left_grip, time, views, &state), XR_SUCCESS);
  ASSERT_EQ(views.size(), 2u);
  EXPECT_TRUE(state.viewStateFlags & XR_VIEW_STATE_POSITION_VALID_BIT);
  XrSpaceLocation head{XR_TYPE_SPACE_LOCATION};
  ASSERT_EQ(xrLocateSpace(view, left_grip, time, &head), XR_SUCCESS);
  // The two eyes straddle the head: their midpoint is the head seen from the grip.
  EXPECT_NEAR((views[0].pose.position.x + views[1].pose.position.x) / 2, head.pose.position.x, tolerance);
  EXPECT_NEAR((views[0].pose.position.y + views[1].pose.position.y) / 2, head.pose.position.y, tolerance);
  EXPECT_NEAR((views[0].pose.position.z + views[1].pose.position.z) / 2, head.pose.position.z, tolerance);
}

using GetLastHaptic = XrResult(XRAPI_PTR*)(XrSession, XrHapticVibration*, XrBool32*, int64_t*);

TEST(SimxrInputState, HapticsAreCheckedAndReachTheHand) {
  const ViveSession ready;
  ASSERT_TRUE(ready.attached());
  const HelloXrActions& a = ready.actions;
  ASSERT_EQ(sync(ready.handle(), a.set), XR_SUCCESS);
  XrHapticVibration vibration{XR_TYPE_HAPTIC_VIBRATION};
  vibration.amplitude = 0.5f;
  vibration.duration = 100'000'000;  // 0.1 s
  vibration.frequency = XR_FREQUENCY_UNSPECIFIED;
  XrHapticActionInfo info{XR_TYPE_HAPTIC_ACTION_INFO};
  info.action = a.vibrate;
  info.subactionPath = a.left;
  const auto* header = reinterpret_cast<const XrHapticBaseHeader*>(&vibration);
  ASSERT_EQ(xrApplyHapticFeedback(ready.handle(), &info, header), XR_SUCCESS);

  const auto last = function<GetLastHaptic>(ready.instance(), "xrGetLastHapticFeedbackMESEN");
  ASSERT_NE(last, nullptr);
  XrHapticVibration felt{};
  XrBool32 stopped = XR_TRUE;
  int64_t count = 0;
  ASSERT_EQ(last(ready.handle(), &felt, &stopped, &count), XR_SUCCESS);
  EXPECT_EQ(count, 1);
  EXPECT_FLOAT_EQ(felt.amplitude, 0.5f);
  EXPECT_EQ(felt.duration, 100'000'000);
  EXPECT_FALSE(stopped);
  ASSERT_EQ(xrStopHapticFeedback(ready.handle(), &info), XR_SUCCESS);
  ASSERT_EQ(last(ready.handle(), &felt, &stopped, &count), XR_SUCCESS);
  EXPECT_TRUE(stopped);

  info.action = a.quit;
  EXPECT_EQ(xrApplyHapticFeedback(ready.handle(), &info, header), XR_ERROR_ACTION_TYPE_MISMATCH);
  info.action = a.vibrate;
  info.subactionPath = path(ready.instance(), "/user/head");
  EXPECT_EQ(xrApplyHapticFeedback(ready.handle(), &info, header), XR_ERROR_PATH_UNSUPPORTED);
  info.subactionPath = XR_NULL_PATH;
  XrHapticVibration wrong{XR_TYPE_ACTION_STATE_BOOLEAN};
  EXPECT_EQ(xrApplyHapticFeedback(ready.handle(), &info, reinterpret_cast<const XrHapticBaseHeader*>(&wrong)),
            XR_ERROR_VALIDATION_FAILURE);
}

TEST(SimxrInputState, BoundSourcesHaveLocalizedNames) {
  ReadySession ready;
  ASSERT_TRUE(ready.focused);
  const HelloXrActions a(ready.instance());
  ASSERT_EQ(a.suggest_vive(ready.instance()), XR_SUCCESS);
  XrBoundSourcesForActionEnumerateInfo info{XR_TYPE_BOUND_SOURCES_FOR_ACTION_ENUMERATE_INFO};
  info.action = a.grab;
  uint32_t count = 0;
  EXPECT_EQ(xrEnumerateBoundSourcesForAction(ready.handle(), &info, 0, &count, nullptr), XR_ERROR_ACTIONSET_NOT_ATTACHED);
  ASSERT_EQ(attach(ready.handle(), {a.set}), XR_SUCCESS);
  ASSERT_EQ(xrEnumerateBoundSourcesForAction(ready.handle(), &info, 0, &count, nullptr), XR_SUCCESS);
  ASSERT_EQ(count, 2u);
  std::vector<XrPath> sources(count);
  ASSERT_EQ(xrEnumerateBoundSourcesForAction(ready.handle(), &info, count, &count, sources.data()), XR_SUCCESS);
  EXPECT_EQ(path_string(ready.instance(), sources[0]), "/user/hand/left/input/trigger/click");
  EXPECT_EQ(path_string(ready.instance(), sources[1]), "/user/hand/right/input/trigger/click");

  const auto name_of = [&](XrPath source, XrInputSourceLocalizedNameFlags flags) {
    XrInputSourceLocalizedNameGetInfo get{XR_TYPE_INPUT_SOURCE_LOCALIZED_NAME_GET_INFO};
    get.sourcePath = source;
    get.whichComponents = flags;
    uint32_t n = 0;
    EXPECT_EQ(xrGetInputSourceLocalizedName(ready.handle(), &get, 0, &n, nullptr), XR_SUCCESS);
    std::string name(n, '\0');
    EXPECT_EQ(xrGetInputSourceLocalizedName(ready.handle(), &get, n, &n, name.data()), XR_SUCCESS);
    name.resize(n > 0 ? n - 1 : 0);
    return name;
  };
  EXPECT_EQ(name_of(sources[0], XR_INPUT_SOURCE_LOCALIZED_NAME_USER_PATH_BIT |
                                    XR_INPUT_SOURCE_LOCALIZED_NAME_INTERACTION_PROFILE_BIT |
                                    XR_INPUT_SOURCE_LOCALIZED_NAME_COMPONENT_BIT),
            "Left Hand Vive Controller Trigger");
  EXPECT_EQ(name_of(sources[1], XR_INPUT_SOURCE_LOCALIZED_NAME_COMPONENT_BIT), "Trigger");
  EXPECT_EQ(name_of(sources[1], XR_INPUT_SOURCE_LOCALIZED_NAME_USER_PATH_BIT), "Right Hand");
  XrInputSourceLocalizedNameGetInfo none{XR_TYPE_INPUT_SOURCE_LOCALIZED_NAME_GET_INFO};
  none.sourcePath = sources[0];
  uint32_t n = 0;
  EXPECT_EQ(xrGetInputSourceLocalizedName(ready.handle(), &none, 0, &n, nullptr), XR_ERROR_VALIDATION_FAILURE);
  none.whichComponents = XR_INPUT_SOURCE_LOCALIZED_NAME_COMPONENT_BIT;
  none.sourcePath = path(ready.instance(), "/user/hand/left/input/laser/click");
  EXPECT_EQ(xrGetInputSourceLocalizedName(ready.handle(), &none, 0, &n, nullptr), XR_ERROR_PATH_UNSUPPORTED);
}

}  // namespace
}  // namespace mesen::simxr::test
