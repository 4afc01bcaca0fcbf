#include "mesen/xr/controls.hpp"

#include <cstring>
#include <utility>

#include "mesen/xr/xr_result.hpp"

namespace mesen::xr {
namespace {

// One suggested binding: an action and the input path under /user/hand/{left,right} (both
// hands), or a full path (when starts with '/user').
struct Binding {
  XrAction Controls::*action;
  const char* path;
};

}  // namespace

XrAction Controls::make_action(const char* name, const char* localized, XrActionType type,
                               const std::vector<XrPath>& subactions) {
  XrActionCreateInfo info{XR_TYPE_ACTION_CREATE_INFO};
  std::strncpy(info.actionName, name, XR_MAX_ACTION_NAME_SIZE - 1);
  std::strncpy(info.localizedActionName, localized, XR_MAX_LOCALIZED_ACTION_NAME_SIZE - 1);
  info.actionType = type;
  info.countSubactionPaths = uint32_t(subactions.size());
  info.subactionPaths = subactions.data();
  XrAction action = XR_NULL_HANDLE;
  check(xrCreateAction(set_, &info, &action), std::string("xrCreateAction(") + name + ")");
  return action;
}

Controls::Controls(const Runtime& runtime, XrSession session) : runtime_(runtime), session_(session) {
  XrActionSetCreateInfo set_info{XR_TYPE_ACTION_SET_CREATE_INFO};
  std::strncpy(set_info.actionSetName, "performer", XR_MAX_ACTION_SET_NAME_SIZE - 1);
  std::strncpy(set_info.localizedActionSetName, "Performer", XR_MAX_LOCALIZED_ACTION_SET_NAME_SIZE - 1);
  check(xrCreateActionSet(runtime.instance(), &set_info, &set_), "xrCreateActionSet");
  hand_paths_ = {runtime.path("/user/hand/left"), runtime.path("/user/hand/right")};
  const std::vector<XrPath> hands(hand_paths_.begin(), hand_paths_.end());
  grip_ = make_action("grip_pose", "Hand grip pose", XR_ACTION_TYPE_POSE_INPUT, hands);
  aim_ = make_action("aim_pose", "Hand aim pose", XR_ACTION_TYPE_POSE_INPUT, hands);
  trigger_ = make_action("trigger", "Trigger", XR_ACTION_TYPE_FLOAT_INPUT, hands);
  squeeze_ = make_action("squeeze", "Squeeze", XR_ACTION_TYPE_FLOAT_INPUT, hands);
  menu_ = make_action("menu", "Menu (hold to calibrate)", XR_ACTION_TYPE_BOOLEAN_INPUT, hands);
  trackpad_click_ = make_action("trackpad_click", "Trackpad click", XR_ACTION_TYPE_BOOLEAN_INPUT, hands);
  trackpad_ = make_action("trackpad", "Trackpad", XR_ACTION_TYPE_VECTOR2F_INPUT, hands);
  haptic_ = make_action("haptic", "Haptics", XR_ACTION_TYPE_VIBRATION_OUTPUT, hands);

  const auto suggest = [&](const char* profile, const std::vector<Binding>& bindings, bool required) {
    std::vector<XrActionSuggestedBinding> suggested;
    for (const Binding& b : bindings) {
      if (std::strncmp(b.path, "/user", 5) == 0) {
        suggested.push_back({this->*b.action, runtime.path(b.path)});
        continue;
      }
      for (const char* hand : {"/user/hand/left", "/user/hand/right"})
        suggested.push_back({this->*b.action, runtime.path((std::string(hand) + b.path).c_str())});
    }
    XrInteractionProfileSuggestedBinding info{XR_TYPE_INTERACTION_PROFILE_SUGGESTED_BINDING};
    info.interactionProfile = runtime.path(profile);
    info.countSuggestedBindings = uint32_t(suggested.size());
    info.suggestedBindings = suggested.data();
    const XrResult r = xrSuggestInteractionProfileBindings(runtime.instance(), &info);
    if (XR_FAILED(r)) {
      if (required) check(r, std::string("xrSuggestInteractionProfileBindings(") + profile + ")");
      warnings_.push_back(describe(std::string("xrSuggestInteractionProfileBindings(") + profile + ")", r) +
                          ": that controller is not bound");
    }
  };
  using C = Controls;
  suggest("/interaction_profiles/htc/vive_controller",
          {{&C::grip_, "/input/grip/pose"}, {&C::aim_, "/input/aim/pose"}, {&C::trigger_, "/input/trigger/value"},
           {&C::squeeze_, "/input/squeeze/click"}, {&C::menu_, "/input/menu/click"},
           {&C::trackpad_click_, "/input/trackpad/click"}, {&C::trackpad_, "/input/trackpad"},
           {&C::haptic_, "/output/haptic"}},
          true);
  suggest("/interaction_profiles/khr/simple_controller",
          {{&C::grip_, "/input/grip/pose"}, {&C::aim_, "/input/aim/pose"}, {&C::trigger_, "/input/select/click"},
           {&C::menu_, "/input/menu/click"}, {&C::haptic_, "/output/haptic"}},
          false);
  // Touch has a menu button on the left hand only (the right one's is the system button).
  suggest("/interaction_profiles/oculus/touch_controller",
          {{&C::grip_, "/input/grip/pose"}, {&C::aim_, "/input/aim/pose"}, {&C::trigger_, "/input/trigger/value"},
           {&C::squeeze_, "/input/squeeze/value"}, {&C::menu_, "/user/hand/left/input/menu/click"},
           {&C::trackpad_click_, "/input/thumbstick/click"}, {&C::trackpad_, "/input/thumbstick"},
           {&C::haptic_, "/output/haptic"}},
          false);
  suggest("/interaction_profiles/valve/index_controller",
          {{&C::grip_, "/input/grip/pose"}, {&C::aim_, "/input/aim/pose"}, {&C::trigger_, "/input/trigger/value"},
           {&C::squeeze_, "/input/squeeze/value"}, {&C::menu_, "/input/b/click"},
           {&C::trackpad_click_, "/input/thumbstick/click"}, {&C::trackpad_, "/input/trackpad"},
           {&C::haptic_, "/output/haptic"}},
          false);
  suggest("/interaction_profiles/microsoft/motion_controller",
          {{&C::grip_, "/input/grip/pose"}, {&C::aim_, "/input/aim/pose"}, {&C::trigger_, "/input/trigger/value"},
           {&C::squeeze_, "/input/squeeze/click"}, {&C::menu_, "/input/menu/click"},
           {&C::trackpad_click_, "/input/trackpad/click"}, {&C::trackpad_, "/input/trackpad"},
           {&C::haptic_, "/output/haptic"}},
          false);

  if (runtime.has_vive_trackers()) {
    chest_path_ = runtime.path("/user/vive_tracker_htcx/role/chest");
    waist_path_ = runtime.path("/user/vive_tracker_htcx/role/waist");
    tracker_ = make_action("chest_tracker", "Chest tracker", XR_ACTION_TYPE_POSE_INPUT, {chest_path_, waist_path_});
    suggest("/interaction_profiles/htc/vive_tracker_htcx",
            {{&C::tracker_, "/user/vive_tracker_htcx/role/chest/input/grip/pose"},
             {&C::tracker_, "/user/vive_tracker_htcx/role/waist/input/grip/pose"}},
            true);
  }
  if (runtime.has_eye_gaze()) {
    gaze_ = make_action("eye_gaze", "Eye gaze", XR_ACTION_TYPE_POSE_INPUT, {});
    suggest("/interaction_profiles/ext/eye_gaze_interaction", {{&C::gaze_, "/user/eyes_ext/input/gaze_ext/pose"}}, true);
  }

  XrSessionActionSetsAttachInfo attach{XR_TYPE_SESSION_ACTION_SETS_ATTACH_INFO};
  attach.countActionSets = 1;
  attach.actionSets = &set_;
  check(xrAttachSessionActionSets(session, &attach), "xrAttachSessionActionSets");

  const auto action_space = [&](XrAction action, XrPath subaction, const char* what) {
    XrActionSpaceCreateInfo info{XR_TYPE_ACTION_SPACE_CREATE_INFO};
    info.action = action;
    info.subactionPath = subaction;
    info.poseInActionSpace.orientation.w = 1.0f;
    XrSpace space = XR_NULL_HANDLE;
    check(xrCreateActionSpace(session, &info, &space), what);
    return space;
  };
  for (size_t h = 0; h < 2; ++h) {
    grip_spaces_[h] = action_space(grip_, hand_paths_[h], "xrCreateActionSpace(grip)");
    aim_spaces_[h] = action_space(aim_, hand_paths_[h], "xrCreateActionSpace(aim)");
  }
  if (tracker_ != XR_NULL_HANDLE) {
    chest_space_ = action_space(tracker_, chest_path_, "xrCreateActionSpace(chest tracker)");
    waist_space_ = action_space(tracker_, waist_path_, "xrCreateActionSpace(waist tracker)");
  }
  if (gaze_ != XR_NULL_HANDLE) gaze_space_ = action_space(gaze_, XR_NULL_PATH, "xrCreateActionSpace(eye gaze)");
}

Controls::~Controls() {
  for (XrSpace s : {grip_spaces_[0], grip_spaces_[1], aim_spaces_[0], aim_spaces_[1], chest_space_, waist_space_, gaze_space_})
    if (s != XR_NULL_HANDLE) xrDestroySpace(s);
  if (set_ != XR_NULL_HANDLE) xrDestroyActionSet(set_);  // and its actions
}

std::optional<XrPosef> Controls::locate(XrSpace space, XrSpace base, XrTime time) const {
  if (space == XR_NULL_HANDLE) return std::nullopt;
  XrSpaceLocation location{XR_TYPE_SPACE_LOCATION};
  if (XR_FAILED(xrLocateSpace(space, base, time, &location))) return std::nullopt;
  const XrSpaceLocationFlags both = XR_SPACE_LOCATION_POSITION_VALID_BIT | XR_SPACE_LOCATION_ORIENTATION_VALID_BIT;
  if ((location.locationFlags & both) != both) return std::nullopt;
  return location.pose;
}

XrResult Controls::read(XrSpace base, XrTime time, ControlsState& out) {
  out = {};
  XrActiveActionSet active{set_, XR_NULL_PATH};
  XrActionsSyncInfo sync{XR_TYPE_ACTIONS_SYNC_INFO};
  sync.countActiveActionSets = 1;
  sync.activeActionSets = &active;
  const XrResult synced = xrSyncActions(session_, &sync);
  if (synced != XR_SUCCESS) return synced;  // XR_SESSION_NOT_FOCUSED: inputs read as idle
  for (size_t h = 0; h < 2; ++h) {
    HandInput& hand = out.hands[h];
    XrActionStateGetInfo get{XR_TYPE_ACTION_STATE_GET_INFO};
    get.subactionPath = hand_paths_[h];
    XrActionStatePose pose_state{XR_TYPE_ACTION_STATE_POSE};
    get.action = grip_;
    if (XR_SUCCEEDED(xrGetActionStatePose(session_, &get, &pose_state)) && pose_state.isActive)
      hand.grip = locate(grip_spaces_[h], base, time);
    get.action = aim_;
    if (XR_SUCCEEDED(xrGetActionStatePose(session_, &get, &pose_state)) && pose_state.isActive)
      hand.aim = locate(aim_spaces_[h], base, time);
    XrActionStateFloat value{XR_TYPE_ACTION_STATE_FLOAT};
    get.action = trigger_;
    if (XR_SUCCEEDED(xrGetActionStateFloat(session_, &get, &value)) && value.isActive) hand.trigger = value.currentState;
    get.action = squeeze_;
    if (XR_SUCCEEDED(xrGetActionStateFloat(session_, &get, &value)) && value.isActive) hand.squeeze = value.currentState;
    XrActionStateBoolean button{XR_TYPE_ACTION_STATE_BOOLEAN};
    get.action = menu_;
    if (XR_SUCCEEDED(xrGetActionStateBoolean(session_, &get, &button)) && button.isActive) hand.menu = button.currentState;
    get.action = trackpad_click_;
    if (XR_SUCCEEDED(xrGetActionStateBoolean(session_, &get, &button)) && button.isActive)
      hand.trackpad_click = button.currentState;
    XrActionStateVector2f pad{XR_TYPE_ACTION_STATE_VECTOR2F};
    get.action = trackpad_;
    if (XR_SUCCEEDED(xrGetActionStateVector2f(session_, &get, &pad)) && pad.isActive) hand.trackpad = pad.currentState;
  }
  if (tracker_ != XR_NULL_HANDLE) {
    out.chest = locate(chest_space_, base, time);
    if (!out.chest) {
      out.chest = locate(waist_space_, base, time);
      out.chest_from_waist = out.chest.has_value();
    }
  }
  if (gaze_ != XR_NULL_HANDLE) out.gaze = locate(gaze_space_, base, time);
  return synced;
}

XrResult Controls::vibrate(int hand, float amplitude, XrDuration duration_ns) {
  XrHapticActionInfo info{XR_TYPE_HAPTIC_ACTION_INFO};
  info.action = haptic_;
  info.subactionPath = hand_paths_[size_t(hand)];
  XrHapticVibration vibration{XR_TYPE_HAPTIC_VIBRATION};
  vibration.amplitude = amplitude;
  vibration.duration = duration_ns;
  vibration.frequency = XR_FREQUENCY_UNSPECIFIED;
  return xrApplyHapticFeedback(session_, &info, reinterpret_cast<const XrHapticBaseHeader*>(&vibration));
}

std::string Controls::profile(int hand) const {
  XrInteractionProfileState state{XR_TYPE_INTERACTION_PROFILE_STATE};
  if (XR_FAILED(xrGetCurrentInteractionProfile(session_, hand_paths_[size_t(hand)], &state)) ||
      state.interactionProfile == XR_NULL_PATH)
    return {};
  char text[XR_MAX_PATH_LENGTH];
  uint32_t length = 0;
  if (XR_FAILED(xrPathToString(runtime_.instance(), state.interactionProfile, sizeof text, &length, text))) return {};
  return text;
}

}  // namespace mesen::xr
