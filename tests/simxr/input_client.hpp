// Test helpers for the input system: a focused headless session, paths, the action set hello_xr
// makes (grab, pose, vibrate, quit on both hands) and the eye gaze action, sessions with either
// attached, syncing them and reading their states.
#pragma once

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "loader_client.hpp"

namespace mesen::simxr::test {

inline XrPath path(XrInstance instance, const char* text) {
  XrPath p = XR_NULL_PATH;
  EXPECT_EQ(xrStringToPath(instance, text, &p), XR_SUCCESS) << text;
  return p;
}

inline std::string path_string(XrInstance instance, XrPath p) {
  char text[XR_MAX_PATH_LENGTH] = {};
  uint32_t n = 0;
  if (XR_FAILED(xrPathToString(instance, p, sizeof text, &n, text))) return "(invalid path)";
  return text;
}

template <typename F>
F function(XrInstance instance, const char* name) {
  PFN_xrVoidFunction f = nullptr;
  EXPECT_EQ(xrGetInstanceProcAddr(instance, name, &f), XR_SUCCESS) << name;
  return reinterpret_cast<F>(f);
}

// A headless session begun and run until FOCUSED (one frame), its events drained.
struct ReadySession : BegunSession {
  explicit ReadySession(const std::vector<const char*>& extensions = {XR_MND_HEADLESS_EXTENSION_NAME})
      : BegunSession(extensions) {
    if (begin_result != XR_SUCCESS || run_frame(handle(), &last_frame) != XR_SUCCESS) return;
    const auto states = poll_states(instance());
    focused = !states.empty() && states.back() == XR_SESSION_STATE_FOCUSED;
  }

  XrFrameState last_frame{XR_TYPE_FRAME_STATE};
  bool focused = false;
};

// A space at an action's pose (for one subaction path, or all); it goes with the session.
inline XrSpace action_space(XrSession session, XrAction action, XrPath subaction_path = XR_NULL_PATH) {
  XrActionSpaceCreateInfo info{XR_TYPE_ACTION_SPACE_CREATE_INFO};
  info.action = action;
  info.subactionPath = subaction_path;
  info.poseInActionSpace = {{0, 0, 0, 1}, {0, 0, 0}};
  XrSpace space = XR_NULL_HANDLE;
  EXPECT_EQ(xrCreateActionSpace(session, &info, &space), XR_SUCCESS);
  return space;
}

inline XrActionSet make_action_set(XrInstance instance, const char* name, const char* localized, uint32_t priority = 0) {
  XrActionSetCreateInfo info{XR_TYPE_ACTION_SET_CREATE_INFO};
  std::strcpy(info.actionSetName, name);
  std::strcpy(info.localizedActionSetName, localized);
  info.priority = priority;
  XrActionSet set = XR_NULL_HANDLE;
  EXPECT_EQ(xrCreateActionSet(instance, &info, &set), XR_SUCCESS) << name;
  return set;
}

inline XrResult try_action(XrActionSet set, const char* name, const char* localized, XrActionType type,
                           const std::vector<XrPath>& subaction_paths, XrAction* action) {
  XrActionCreateInfo info{XR_TYPE_ACTION_CREATE_INFO};
  std::strcpy(info.actionName, name);
  std::strcpy(info.localizedActionName, localized);
  info.actionType = type;
  info.countSubactionPaths = static_cast<uint32_t>(subaction_paths.size());
  info.subactionPaths = subaction_paths.empty() ? nullptr : subaction_paths.data();
  return xrCreateAction(set, &info, action);
}

inline XrAction make_action(XrActionSet set, const char* name, XrActionType type,
                            const std::vector<XrPath>& subaction_paths) {
  XrAction action = XR_NULL_HANDLE;
  EXPECT_EQ(try_action(set, name, name, type, subaction_paths, &action), XR_SUCCESS) << name;
  return action;
}

inline XrResult suggest(XrInstance instance, const char* profile,
                        const std::vector<std::pair<XrAction, const char*>>& bindings) {
  std::vector<XrActionSuggestedBinding> suggested;
  for (const auto& [action, binding] : bindings) suggested.push_back({action, path(instance, binding)});
  XrInteractionProfileSuggestedBinding info{XR_TYPE_INTERACTION_PROFILE_SUGGESTED_BINDING};
  info.interactionProfile = path(instance, profile);
  info.countSuggestedBindings = static_cast<uint32_t>(suggested.size());
  info.suggestedBindings = suggested.data();
  return xrSuggestInteractionProfileBindings(instance, &info);
}

inline XrResult attach(XrSession session, const std::vector<XrActionSet>& sets) {
  XrSessionActionSetsAttachInfo info{XR_TYPE_SESSION_ACTION_SETS_ATTACH_INFO};
  info.countActionSets = static_cast<uint32_t>(sets.size());
  info.actionSets = sets.data();
  return xrAttachSessionActionSets(session, &info);
}

inline XrResult sync(XrSession session, XrActionSet set, XrPath subaction_path = XR_NULL_PATH) {
  XrActiveActionSet active{set, subaction_path};
  XrActionsSyncInfo info{XR_TYPE_ACTIONS_SYNC_INFO};
  info.countActiveActionSets = 1;
  info.activeActionSets = &active;
  return xrSyncActions(session, &info);
}

inline XrActionStateGetInfo get_info(XrAction action, XrPath subaction_path = XR_NULL_PATH) {
  XrActionStateGetInfo info{XR_TYPE_ACTION_STATE_GET_INFO};
  info.action = action;
  info.subactionPath = subaction_path;
  return info;
}

// An action's state of type State, as the getter for it returns it.
template <typename State>
State action_state(XrSession session, XrAction action, XrPath subaction_path, XrStructureType type,
                   XrResult (*get)(XrSession, const XrActionStateGetInfo*, State*)) {
  const auto info = get_info(action, subaction_path);
  State state{type};
  EXPECT_EQ(get(session, &info, &state), XR_SUCCESS);
  return state;
}

inline XrActionStateBoolean boolean_state(XrSession session, XrAction action, XrPath subaction_path = XR_NULL_PATH) {
  return action_state(session, action, subaction_path, XR_TYPE_ACTION_STATE_BOOLEAN, xrGetActionStateBoolean);
}

inline XrActionStatePose pose_state(XrSession session, XrAction action, XrPath subaction_path = XR_NULL_PATH) {
  return action_state(session, action, subaction_path, XR_TYPE_ACTION_STATE_POSE, xrGetActionStatePose);
}

inline XrActionStateFloat float_state(XrSession session, XrAction action, XrPath subaction_path = XR_NULL_PATH) {
  return action_state(session, action, subaction_path, XR_TYPE_ACTION_STATE_FLOAT, xrGetActionStateFloat);
}

// The actions hello_xr makes, on both hands (its openxr_program.cpp InitializeActions).
struct HelloXrActions {
  explicit HelloXrActions(XrInstance instance)
      : left(path(instance, "/user/hand/left")), right(path(instance, "/user/hand/right")) {
    set = make_action_set(instance, "gameplay", "Gameplay");
    grab = make_action(set, "grab_object", XR_ACTION_TYPE_FLOAT_INPUT, {left, right});
    pose = make_action(set, "hand_pose", XR_ACTION_TYPE_POSE_INPUT, {left, right});
    vibrate = make_action(set, "vibrate_hand", XR_ACTION_TYPE_VIBRATION_OUTPUT, {left, right});
    quit = make_action(set, "quit_session", XR_ACTION_TYPE_BOOLEAN_INPUT, {left, right});
  }
  // hello_xr's bindings for one profile, all of one pattern: grab and quit on a component of each
  // hand's input (quit on the left hand only where the profile has it there only), the grip pose
  // and the haptic output on both hands.
  XrResult suggest_hello_xr(XrInstance instance, const char* profile, const std::string& grab_component,
                            const std::string& quit_component, bool quit_on_right = true) const {
    const std::string left_hand = "/user/hand/left/", right_hand = "/user/hand/right/";
    const std::string paths[] = {left_hand + "input/" + grab_component, right_hand + "input/" + grab_component,
                                 left_hand + "input/grip/pose",         right_hand + "input/grip/pose",
                                 left_hand + "input/" + quit_component, right_hand + "input/" + quit_component,
                                 left_hand + "output/haptic",           right_hand + "output/haptic"};
    std::vector<std::pair<XrAction, const char*>> bindings{
        {grab, paths[0].c_str()}, {grab, paths[1].c_str()}, {pose, paths[2].c_str()}, {pose, paths[3].c_str()},
        {quit, paths[4].c_str()}, {quit, paths[5].c_str()}, {vibrate, paths[6].c_str()}, {vibrate, paths[7].c_str()}};
    if (!quit_on_right) bindings.erase(bindings.begin() + 5);
    return suggest(instance, profile, bindings);
  }
  // hello_xr's Vive bindings.
  XrResult suggest_vive(XrInstance instance) const {
    return suggest_hello_xr(instance, "/interaction_profiles/htc/vive_controller", "trigger/click", "menu/click");
  }
  XrPath left;
  XrPath right;
  XrActionSet set = XR_NULL_HANDLE;
  XrAction grab = XR_NULL_HANDLE;
  XrAction pose = XR_NULL_HANDLE;
  XrAction vibrate = XR_NULL_HANDLE;
  XrAction quit = XR_NULL_HANDLE;
};

// One pose action on the eyes and its binding in the eye gaze profile (XR_EXT_eye_gaze_interaction).
struct EyeGazeAction {
  explicit EyeGazeAction(XrInstance instance) : eyes(path(instance, "/user/eyes_ext")) {
    set = make_action_set(instance, "gaze", "Gaze");
    pose = make_action(set, "gaze_pose", XR_ACTION_TYPE_POSE_INPUT, {eyes});
  }
  XrResult suggest_eye_gaze(XrInstance instance) const {
    return suggest(instance, "/interaction_profiles/ext/eye_gaze_interaction",
                   {{pose, "/user/eyes_ext/input/gaze_ext/pose"}});
  }
  XrPath eyes;
  XrActionSet set = XR_NULL_HANDLE;
  XrAction pose = XR_NULL_HANDLE;
};

// A focused session with Actions made (HelloXrActions, EyeGazeAction), their bindings suggested
// by suggest_bindings and their set attached: where an app stands when its frame loop starts
// syncing. Nothing synced, no event polled yet.
template <typename Actions, XrResult (Actions::*suggest_bindings)(XrInstance) const>
struct AttachedSession : ReadySession {
  explicit AttachedSession(const std::vector<const char*>& extensions = {XR_MND_HEADLESS_EXTENSION_NAME})
      : ReadySession(extensions), actions(instance()) {
    if (!focused) return;
    suggest_result = (actions.*suggest_bindings)(instance());
    if (suggest_result == XR_SUCCESS) attach_result = attach(handle(), {actions.set});
  }
  // Which step failed, and with what, if one did.
  ::testing::AssertionResult attached() const {
    if (!focused) {
      const ::testing::AssertionResult begun = ok();
      return ::testing::AssertionFailure() << "not FOCUSED after one frame" << (begun ? "" : ": ") << begun.message();
    }
    if (suggest_result != XR_SUCCESS)
      return ::testing::AssertionFailure() << "xrSuggestInteractionProfileBindings returned " << suggest_result;
    if (attach_result != XR_SUCCESS)
      return ::testing::AssertionFailure() << "xrAttachSessionActionSets returned " << attach_result;
    return ::testing::AssertionSuccess();
  }

  Actions actions;
  XrResult suggest_result = XR_ERROR_RUNTIME_FAILURE;
  XrResult attach_result = XR_ERROR_RUNTIME_FAILURE;
};

// hello_xr's actions on its Vive bindings.
using ViveSession = AttachedSession<HelloXrActions, &HelloXrActions::suggest_vive>;
// The eye gaze pose action on the eye gaze profile; needs eye_gaze_extensions.
using EyeGazeSession = AttachedSession<EyeGazeAction, &EyeGazeAction::suggest_eye_gaze>;

// The input extensions a client enables besides headless.
inline const std::vector<const char*> eye_gaze_extensions{XR_MND_HEADLESS_EXTENSION_NAME,
                                                          XR_EXT_EYE_GAZE_INTERACTION_EXTENSION_NAME};
inline const std::vector<const char*> tracker_extensions{XR_MND_HEADLESS_EXTENSION_NAME,
                                                         XR_HTCX_VIVE_TRACKER_INTERACTION_EXTENSION_NAME};

// Every event type queued now, in order; interaction profile changes counted.
inline std::vector<XrStructureType> poll_event_types(XrInstance instance) {
  std::vector<XrStructureType> types;
  for (;;) {
    XrEventDataBuffer event{XR_TYPE_EVENT_DATA_BUFFER};
    const XrResult r = xrPollEvent(instance, &event);
    if (r != XR_SUCCESS) return types;
    types.push_back(event.type);
  }
}

}  // namespace mesen::simxr::test
