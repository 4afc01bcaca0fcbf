// Test helpers for the input system: a focused headless session, paths, the action set hello_xr
// makes (grab, pose, vibrate, quit on both hands) and syncing it.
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
struct ReadySession {
  explicit ReadySession(const std::vector<const char*>& extensions = {XR_MND_HEADLESS_EXTENSION_NAME})
      : client(extensions), session(client) {
    if (session.create_result != XR_SUCCESS || begin_stereo(session.session) != XR_SUCCESS) return;
    if (run_frame(session.session, &last_frame) != XR_SUCCESS) return;
    const auto states = poll_states(client.instance);
    focused = !states.empty() && states.back() == XR_SESSION_STATE_FOCUSED;
  }
  XrInstance instance() const { return client.instance; }
  XrSession handle() const { return session.session; }

  Client client;
  Session session;
  XrFrameState last_frame{XR_TYPE_FRAME_STATE};
  bool focused = false;
};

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

inline XrActionStateBoolean boolean_state(XrSession session, XrAction action, XrPath subaction_path = XR_NULL_PATH) {
  const auto info = get_info(action, subaction_path);
  XrActionStateBoolean state{XR_TYPE_ACTION_STATE_BOOLEAN};
  EXPECT_EQ(xrGetActionStateBoolean(session, &info, &state), XR_SUCCESS);
  return state;
}

inline XrActionStateFloat float_state(XrSession session, XrAction action, XrPath subaction_path = XR_NULL_PATH) {
  const auto info = get_info(action, subaction_path);
  XrActionStateFloat state{XR_TYPE_ACTION_STATE_FLOAT};
  EXPECT_EQ(xrGetActionStateFloat(session, &info, &state), XR_SUCCESS);
  return state;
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
  // hello_xr's Vive bindings.
  XrResult suggest_vive(XrInstance instance) const {
    return suggest(instance, "/interaction_profiles/htc/vive_controller",
                   {{grab, "/user/hand/left/input/trigger/click"},
                    {grab, "/user/hand/right/input/trigger/click"},
                    {pose, "/user/hand/left/input/grip/pose"},
                    {pose, "/user/hand/right/input/grip/pose"},
                    {quit, "/user/hand/left/input/menu/click"},
                    {quit, "/user/hand/right/input/menu/click"},
                    {vibrate, "/user/hand/left/output/haptic"},
                    {vibrate, "/user/hand/right/output/haptic"}});
  }
  XrPath left;
  XrPath right;
  XrActionSet set = XR_NULL_HANDLE;
  XrAction grab = XR_NULL_HANDLE;
  XrAction pose = XR_NULL_HANDLE;
  XrAction vibrate = XR_NULL_HANDLE;
  XrAction quit = XR_NULL_HANDLE;
};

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
