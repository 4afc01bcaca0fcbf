// Action sets, actions, suggested bindings and attaching (spec §11.2–11.5) through the real
// loader: the spec's error codes for bad names, paths, types and call order, every profile
// hello_xr suggests accepted, and the Vive profile current after attach.
#include <algorithm>

#include "input_client.hpp"

namespace mesen::simxr::test {
namespace {

constexpr const char* vive = "/interaction_profiles/htc/vive_controller";

TEST(SimxrActions, NamesArePathElementsUniquePerInstance) {
  Client client;
  ASSERT_EQ(client.create_result, XR_SUCCESS);
  XrActionSetCreateInfo info{XR_TYPE_ACTION_SET_CREATE_INFO};
  XrActionSet set = XR_NULL_HANDLE;
  const auto create = [&](const char* name, const char* localized) {
    std::strcpy(info.actionSetName, name);
    std::strcpy(info.localizedActionSetName, localized);
    return xrCreateActionSet(client.instance, &info, &set);
  };
  // Not a well-formed path element: PATH_FORMAT_INVALID; empty: NAME_INVALID.
  EXPECT_EQ(create("Gameplay", "Gameplay"), XR_ERROR_PATH_FORMAT_INVALID);  // upper case
  EXPECT_EQ(create("game play", "Gameplay"), XR_ERROR_PATH_FORMAT_INVALID);
  EXPECT_EQ(create("game/play", "Gameplay"), XR_ERROR_PATH_FORMAT_INVALID);
  EXPECT_EQ(create("...", "Gameplay"), XR_ERROR_PATH_FORMAT_INVALID);
  EXPECT_EQ(create("", "Gameplay"), XR_ERROR_NAME_INVALID);
  EXPECT_EQ(create("gameplay", ""), XR_ERROR_LOCALIZED_NAME_INVALID);
  ASSERT_EQ(create("game-play_1.0", "Gameplay"), XR_SUCCESS);
  const XrActionSet first = set;
  EXPECT_EQ(create("game-play_1.0", "Other"), XR_ERROR_NAME_DUPLICATED);
  EXPECT_EQ(create("other", "Gameplay"), XR_ERROR_LOCALIZED_NAME_DUPLICATED);
  // A destroyed set's names are free again, and its handle is gone.
  ASSERT_EQ(xrDestroyActionSet(first), XR_SUCCESS);
  EXPECT_EQ(create("game-play_1.0", "Gameplay"), XR_SUCCESS);
  EXPECT_EQ(xrDestroyActionSet(first), XR_ERROR_HANDLE_INVALID);
}

TEST(SimxrActions, ActionsNeedTopLevelSubactionPathsAndUniqueNames) {
  Client client;
  ASSERT_EQ(client.create_result, XR_SUCCESS);
  const XrActionSet set = make_action_set(client.instance, "gameplay", "Gameplay");
  const XrPath left = path(client.instance, "/user/hand/left");
  XrAction action = XR_NULL_HANDLE;
  EXPECT_EQ(try_action(set, "grab", "Grab", XR_ACTION_TYPE_BOOLEAN_INPUT,
                       {path(client.instance, "/user/hand/left/input/trigger")}, &action),
            XR_ERROR_PATH_UNSUPPORTED);
  EXPECT_EQ(try_action(set, "grab", "Grab", XR_ACTION_TYPE_BOOLEAN_INPUT, {left, left}, &action),
            XR_ERROR_PATH_UNSUPPORTED);
  EXPECT_EQ(try_action(set, "grab", "Grab", XR_ACTION_TYPE_BOOLEAN_INPUT, {XrPath{123456}}, &action),
            XR_ERROR_PATH_INVALID);
  // Tracker roles are top-level paths only with XR_HTCX_vive_tracker_interaction.
  EXPECT_EQ(try_action(set, "grab", "Grab", XR_ACTION_TYPE_BOOLEAN_INPUT,
                       {path(client.instance, "/user/vive_tracker_htcx/role/chest")}, &action),
            XR_ERROR_PATH_UNSUPPORTED);
  EXPECT_EQ(try_action(set, "grab", "Grab", static_cast<XrActionType>(7), {left}, &action),
            XR_ERROR_VALIDATION_FAILURE);
  EXPECT_EQ(try_action(set, "Grab", "Grab", XR_ACTION_TYPE_BOOLEAN_INPUT, {left}, &action),
            XR_ERROR_PATH_FORMAT_INVALID);
  EXPECT_EQ(try_action(set, "", "Grab", XR_ACTION_TYPE_BOOLEAN_INPUT, {left}, &action), XR_ERROR_NAME_INVALID);
  EXPECT_EQ(try_action(set, "grab", "", XR_ACTION_TYPE_BOOLEAN_INPUT, {left}, &action),
            XR_ERROR_LOCALIZED_NAME_INVALID);
  const std::vector<XrPath> every_top_level{left,
                                            path(client.instance, "/user/hand/right"),
                                            path(client.instance, "/user/head"),
                                            path(client.instance, "/user/gamepad"),
                                            path(client.instance, "/user/treadmill")};
  for (const XrActionType type : {XR_ACTION_TYPE_BOOLEAN_INPUT, XR_ACTION_TYPE_FLOAT_INPUT,
                                  XR_ACTION_TYPE_VECTOR2F_INPUT, XR_ACTION_TYPE_POSE_INPUT,
                                  XR_ACTION_TYPE_VIBRATION_OUTPUT}) {
    const std::string name = "action_" + std::to_string(type);
    EXPECT_EQ(try_action(set, name.c_str(), name.c_str(), type, every_top_level, &action), XR_SUCCESS) << type;
  }
  EXPECT_EQ(try_action(set, "action_1", "Another", XR_ACTION_TYPE_BOOLEAN_INPUT, {}, &action),
            XR_ERROR_NAME_DUPLICATED);
  EXPECT_EQ(try_action(set, "another", "action_1", XR_ACTION_TYPE_BOOLEAN_INPUT, {}, &action),
            XR_ERROR_LOCALIZED_NAME_DUPLICATED);
  // The same name in another set is fine.
  const XrActionSet other = make_action_set(client.instance, "menu", "Menu");
  EXPECT_EQ(try_action(other, "action_1", "action_1", XR_ACTION_TYPE_BOOLEAN_INPUT, {}, &action), XR_SUCCESS);
  ASSERT_EQ(xrDestroyAction(action), XR_SUCCESS);
  EXPECT_EQ(xrDestroyAction(action), XR_ERROR_HANDLE_INVALID);
}

TEST(SimxrActions, EveryProfileHelloXrSuggestsIsAccepted) {
  Client client;
  ASSERT_EQ(client.create_result, XR_SUCCESS);
  const HelloXrActions a(client.instance);
  // hello_xr's suggested bindings, profile by profile (openxr_program.cpp InitializeActions), all
  // into the one instance.
  struct Profile {
    const char* profile;
    const char* grab_component;
    const char* quit_component;
    bool quit_on_right;
  };
  const Profile hello_xr_profiles[] = {
      {"/interaction_profiles/khr/simple_controller", "select/click", "menu/click", true},
      {"/interaction_profiles/oculus/touch_controller", "squeeze/value", "menu/click", false},  // menu: left only
      {vive, "trigger/click", "menu/click", true},
      {"/interaction_profiles/valve/index_controller", "squeeze/force", "b/click", true},
      {"/interaction_profiles/microsoft/motion_controller", "squeeze/click", "menu/click", true},
  };
  for (const Profile& p : hello_xr_profiles)
    EXPECT_EQ(a.suggest_hello_xr(client.instance, p.profile, p.grab_component, p.quit_component, p.quit_on_right),
              XR_SUCCESS)
        << p.profile;
}

TEST(SimxrActions, BindingsOutsideTheProfileAreUnsupported) {
  Client client;
  ASSERT_EQ(client.create_result, XR_SUCCESS);
  const HelloXrActions a(client.instance);
  EXPECT_EQ(suggest(client.instance, vive, {{a.quit, "/user/hand/left/input/laser/click"}}), XR_ERROR_PATH_UNSUPPORTED);
  EXPECT_EQ(suggest(client.instance, vive, {{a.quit, "/user/head/input/menu/click"}}), XR_ERROR_PATH_UNSUPPORTED);
  EXPECT_EQ(suggest(client.instance, vive, {{a.quit, "/user/hand/left/input/thumbstick/click"}}),
            XR_ERROR_PATH_UNSUPPORTED);  // a Vive wand has a trackpad
  EXPECT_EQ(suggest(client.instance, "/interaction_profiles/acme/laser_glove", {{a.quit, "/user/hand/left/input/menu/click"}}),
            XR_ERROR_PATH_UNSUPPORTED);
  // Touch's X button is on the left controller only.
  EXPECT_EQ(suggest(client.instance, "/interaction_profiles/oculus/touch_controller",
                    {{a.quit, "/user/hand/right/input/x/click"}}),
            XR_ERROR_PATH_UNSUPPORTED);
  // The extensions' profiles need their extensions.
  EXPECT_EQ(suggest(client.instance, "/interaction_profiles/htc/vive_tracker_htcx",
                    {{a.quit, "/user/vive_tracker_htcx/role/chest/input/menu/click"}}),
            XR_ERROR_PATH_UNSUPPORTED);
  EXPECT_EQ(suggest(client.instance, "/interaction_profiles/ext/eye_gaze_interaction",
                    {{a.pose, "/user/eyes_ext/input/gaze_ext/pose"}}),
            XR_ERROR_PATH_UNSUPPORTED);
  // Short forms: the identifier alone (spec §6.3.2).
  EXPECT_EQ(suggest(client.instance, vive,
                    {{a.grab, "/user/hand/left/input/trigger"},
                     {a.quit, "/user/hand/left/input/menu"},
                     {a.pose, "/user/hand/left/input/aim"}}),
            XR_SUCCESS);
  XrInteractionProfileSuggestedBinding empty{XR_TYPE_INTERACTION_PROFILE_SUGGESTED_BINDING};
  empty.interactionProfile = path(client.instance, vive);
  EXPECT_EQ(xrSuggestInteractionProfileBindings(client.instance, &empty), XR_ERROR_VALIDATION_FAILURE);
}

TEST(SimxrActions, AttachOnceThenNoMoreActionsOrBindings) {
  ReadySession ready;
  ASSERT_TRUE(ready.focused);
  const HelloXrActions a(ready.instance());
  ASSERT_EQ(a.suggest_vive(ready.instance()), XR_SUCCESS);
  XrInteractionProfileState state{XR_TYPE_INTERACTION_PROFILE_STATE};
  EXPECT_EQ(xrGetCurrentInteractionProfile(ready.handle(), a.left, &state), XR_ERROR_ACTIONSET_NOT_ATTACHED);
  ASSERT_EQ(attach(ready.handle(), {a.set}), XR_SUCCESS);
  EXPECT_EQ(attach(ready.handle(), {a.set}), XR_ERROR_ACTIONSETS_ALREADY_ATTACHED);
  XrAction late = XR_NULL_HANDLE;
  EXPECT_EQ(try_action(a.set, "late", "Late", XR_ACTION_TYPE_BOOLEAN_INPUT, {}, &late),
            XR_ERROR_ACTIONSETS_ALREADY_ATTACHED);
  EXPECT_EQ(a.suggest_vive(ready.instance()), XR_ERROR_ACTIONSETS_ALREADY_ATTACHED);
  // A set made after attaching may still be filled, but never attached to this session.
  const XrActionSet later = make_action_set(ready.instance(), "later", "Later");
  EXPECT_EQ(try_action(later, "late", "Late", XR_ACTION_TYPE_BOOLEAN_INPUT, {}, &late), XR_SUCCESS);
  EXPECT_EQ(sync(ready.handle(), later), XR_ERROR_ACTIONSET_NOT_ATTACHED);
}

TEST(SimxrActions, ViveProfileIsCurrentAfterAttach) {
  const ViveSession ready;
  ASSERT_TRUE(ready.attached());
  const HelloXrActions& a = ready.actions;
  const auto events = poll_event_types(ready.instance());
  EXPECT_EQ(std::count(events.begin(), events.end(), XR_TYPE_EVENT_DATA_INTERACTION_PROFILE_CHANGED), 1);
  for (const XrPath hand : {a.left, a.right}) {
    XrInteractionProfileState state{XR_TYPE_INTERACTION_PROFILE_STATE};
    ASSERT_EQ(xrGetCurrentInteractionProfile(ready.handle(), hand, &state), XR_SUCCESS);
    EXPECT_EQ(path_string(ready.instance(), state.interactionProfile), vive);
  }
  XrInteractionProfileState state{XR_TYPE_INTERACTION_PROFILE_STATE};
  ASSERT_EQ(xrGetCurrentInteractionProfile(ready.handle(), path(ready.instance(), "/user/head"), &state), XR_SUCCESS);
  EXPECT_EQ(state.interactionProfile, XR_NULL_PATH);
  EXPECT_EQ(xrGetCurrentInteractionProfile(ready.handle(), path(ready.instance(), "/user/hand/left/input"), &state),
            XR_ERROR_PATH_UNSUPPORTED);
  EXPECT_EQ(xrGetCurrentInteractionProfile(ready.handle(), XrPath{987654}, &state), XR_ERROR_PATH_INVALID);
  // Syncing again changes nothing: no second event.
  ASSERT_EQ(sync(ready.handle(), a.set), XR_SUCCESS);
  EXPECT_EQ(poll_event_types(ready.instance()), std::vector<XrStructureType>{});
}

TEST(SimxrActions, SimpleControllerIsEmulatedWhenViveIsNotSuggested) {
  ReadySession ready;
  ASSERT_TRUE(ready.focused);
  const HelloXrActions a(ready.instance());
  ASSERT_EQ(suggest(ready.instance(), "/interaction_profiles/valve/index_controller",
                    {{a.quit, "/user/hand/left/input/b/click"}}),
            XR_SUCCESS);
  ASSERT_EQ(suggest(ready.instance(), "/interaction_profiles/khr/simple_controller",
                    {{a.quit, "/user/hand/left/input/select/click"}}),
            XR_SUCCESS);
  ASSERT_EQ(attach(ready.handle(), {a.set}), XR_SUCCESS);
  XrInteractionProfileState state{XR_TYPE_INTERACTION_PROFILE_STATE};
  ASSERT_EQ(xrGetCurrentInteractionProfile(ready.handle(), a.left, &state), XR_SUCCESS);
  EXPECT_EQ(path_string(ready.instance(), state.interactionProfile), "/interaction_profiles/khr/simple_controller");
  // The right hand has no suggested binding in any profile the runtime can drive.
  ASSERT_EQ(xrGetCurrentInteractionProfile(ready.handle(), a.right, &state), XR_SUCCESS);
  EXPECT_EQ(state.interactionProfile, XR_NULL_PATH);
}

TEST(SimxrActions, NoSuggestionsMeansNoProfileAndNoEvent) {
  ReadySession ready;
  ASSERT_TRUE(ready.focused);
  const HelloXrActions a(ready.instance());
  ASSERT_EQ(attach(ready.handle(), {a.set}), XR_SUCCESS);
  EXPECT_EQ(poll_event_types(ready.instance()), std::vector<XrStructureType>{});
  XrInteractionProfileState state{XR_TYPE_INTERACTION_PROFILE_STATE};
  ASSERT_EQ(xrGetCurrentInteractionProfile(ready.handle(), a.left, &state), XR_SUCCESS);
  EXPECT_EQ(state.interactionProfile, XR_NULL_PATH);
}

}  // namespace
}  // namespace mesen::simxr::test
