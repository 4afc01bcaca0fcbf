// xrSyncActions and the action states it fixes (spec §11.5 "Action Synchronization", §11.6
// "Querying Action State"): which bound sources are active, and several sources combined into
// one value per subaction path (boolean: OR; float: largest magnitude; vector2f: longest).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "api.hpp"
#include "input.hpp"
#include "pose_math.hpp"

namespace mesen::simxr {
namespace {

// A 1-D value read as a boolean: pressed from half way (spec §11.4 leaves the threshold to
// the runtime; no hysteresis, the scenario's values are clean).
constexpr float press_threshold = 0.5f;

// The Vive wand's pointing ray leaves its tip 5 cm ahead of the grip, pitched 15° down from
// the grip's forward (-Z): grip_from_aim.
const float aim_pitch_rad = -15.0f * std::numbers::pi_v<float> / 180.0f;  // about the grip's +X
const XrPosef grip_from_aim{{std::sin(aim_pitch_rad / 2.0f), 0.0f, 0.0f, std::cos(aim_pitch_rad / 2.0f)},
                            {0.0f, 0.0f, -0.05f}};

// The scenario's name of a profile component on the Vive controller (its own profile names
// them, "trigger/value"); the emulated simple controller's select is the trigger's click.
std::string scenario_component(const SessionInput& input, const std::string& top_level, const std::string& subpath) {
  std::string component = subpath.starts_with("input/") ? subpath.substr(6) : subpath;
  const auto profile = input.current_profile.find(top_level);
  if (profile != input.current_profile.end()) {
    const std::string* name = path_text(*input.instance, profile->second);
    if (name != nullptr && *name == simple_controller_profile && component == "select/click") component = "trigger/click";
  }
  return component;
}

bool in_active_sets(const BoundSource& source, const std::vector<XrActiveActionSet>& active, const XrInstance_T& instance) {
  for (const auto& a : active) {
    if (a.actionSet != source.action->set) continue;
    if (a.subactionPath == XR_NULL_PATH) return true;
    const std::string* text = path_text(instance, a.subactionPath);
    if (text != nullptr && *text == source.source.top_level) return true;
  }
  return false;
}

// One source's contribution: x (and y) in the action's type.
ActionValue sample(const SessionInput& input, const BoundSource& source, double t_s) {
  ActionValue v;
  v.active = true;
  const auto& s = source.source;
  if (s.conversion == Conversion::vector2) {
    v.x = read_value(input, s.top_level, s.subpath + "/x", t_s);
    v.y = read_value(input, s.top_level, s.subpath + "/y", t_s);
    return v;
  }
  const XrActionType type = source.action->type;
  if (type != XR_ACTION_TYPE_BOOLEAN_INPUT && type != XR_ACTION_TYPE_FLOAT_INPUT) return v;
  const float raw = read_value(input, s.top_level, s.subpath, t_s);
  const bool as_bool = type == XR_ACTION_TYPE_BOOLEAN_INPUT || s.conversion == Conversion::to_float;
  v.x = as_bool ? (raw >= press_threshold ? 1.0f : 0.0f) : raw;
  return v;
}

// Combines the sources' values into an action's value (spec §11.6 "Input Action State").
void combine(ActionValue& into, const ActionValue& v, XrActionType type) {
  if (!into.active) {
    into = v;
    return;
  }
  if (type == XR_ACTION_TYPE_BOOLEAN_INPUT) into.x = std::max(into.x, v.x);
  if (type == XR_ACTION_TYPE_FLOAT_INPUT && std::fabs(v.x) > std::fabs(into.x)) into.x = v.x;
  if (type == XR_ACTION_TYPE_VECTOR2F_INPUT && v.x * v.x + v.y * v.y > into.x * into.x + into.y * into.y) {
    into.x = v.x;
    into.y = v.y;
  }
}

XrResult check_active_sets(const XrSession_T& session, const XrActionsSyncInfo& info) {
  const SessionInput* input = session.input.get();
  for (uint32_t i = 0; i < info.countActiveActionSets; ++i) {
    const XrActiveActionSet& a = info.activeActionSets[i];
    if (!valid(a.actionSet) || a.actionSet->instance != session.instance) return XR_ERROR_HANDLE_INVALID;
    if (input == nullptr || std::find(input->attached.begin(), input->attached.end(), a.actionSet) == input->attached.end())
      return XR_ERROR_ACTIONSET_NOT_ATTACHED;
    if (a.subactionPath == XR_NULL_PATH) continue;
    if (path_text(*session.instance, a.subactionPath) == nullptr) return XR_ERROR_PATH_INVALID;
    const auto& actions = a.actionSet->actions;
    const bool declared = std::any_of(actions.begin(), actions.end(), [&](const auto& action) {
      const auto& paths = action->subaction_paths;
      return std::find(paths.begin(), paths.end(), a.subactionPath) != paths.end();
    });
    if (!declared) return XR_ERROR_PATH_UNSUPPORTED;
  }
  return XR_SUCCESS;
}

}  // namespace

float read_value(const SessionInput& input, const std::string& top_level, const std::string& subpath, double t_s) {
  const auto overridden = input.overrides.values.find(top_level + "/" + subpath);
  if (overridden != input.overrides.values.end()) return overridden->second;
  const std::string device = device_of(*input.instance, top_level);
  if (device.empty()) return 0.0f;
  return input.instance->scenario.input(device, scenario_component(input, top_level, subpath), t_s);
}

std::optional<DevicePose> read_pose(const SessionInput& input, const std::string& top_level,
                                    const std::string& subpath, double t_s) {
  const auto overridden = input.overrides.poses.find(top_level + "/" + subpath);
  if (overridden != input.overrides.poses.end()) return DevicePose{overridden->second, {}, {}};
  const std::string device = device_of(*input.instance, top_level);
  if (device.empty()) return std::nullopt;
  if (device == "eyes") return input.instance->scenario.eye_gaze_pose(t_s);
  DevicePose pose = input.instance->scenario.pose(device, t_s);  // the scenario's pose is the grip
  if (subpath == "input/aim/pose") {
    // A point fixed on a rigid body moves at v + ω × r, r its offset in stage.
    const XrVector3f r = rotate(pose.stage_from_device.orientation, grip_from_aim.position);
    const XrVector3f w_x_r = cross(pose.angular_velocity_radps, r);
    pose.stage_from_device = compose(pose.stage_from_device, grip_from_aim);
    pose.linear_velocity_mps = {pose.linear_velocity_mps.x + w_x_r.x, pose.linear_velocity_mps.y + w_x_r.y,
                                pose.linear_velocity_mps.z + w_x_r.z};
  }
  return pose;
}

bool serves(const XrInstance_T& instance, const BoundSource& source, XrPath subaction_path) {
  if (subaction_path == XR_NULL_PATH) return true;
  const std::string* text = path_text(instance, subaction_path);
  return text != nullptr && *text == source.source.top_level;
}

XrResult check_action_query(const XrSession_T& session, const XrAction_T& action, XrActionType type,
                            XrPath subaction_path) {
  if (action.set->instance != session.instance) return XR_ERROR_HANDLE_INVALID;
  const SessionInput* input = session.input.get();
  if (input == nullptr || std::find(input->attached.begin(), input->attached.end(), action.set) == input->attached.end())
    return XR_ERROR_ACTIONSET_NOT_ATTACHED;
  if (action.type != type) return XR_ERROR_ACTION_TYPE_MISMATCH;
  if (subaction_path == XR_NULL_PATH) return XR_SUCCESS;
  if (path_text(*session.instance, subaction_path) == nullptr) return XR_ERROR_PATH_INVALID;
  const auto& paths = action.subaction_paths;
  return std::find(paths.begin(), paths.end(), subaction_path) != paths.end() ? XR_SUCCESS : XR_ERROR_PATH_UNSUPPORTED;
}

XrResult sync_actions(XrSession session, const XrActionsSyncInfo* info) {
  std::lock_guard lock(registry().mutex);
  if (const XrResult r = check_session(session); r != XR_SUCCESS) return r;
  if (info == nullptr || info->type != XR_TYPE_ACTIONS_SYNC_INFO ||
      (info->countActiveActionSets > 0 && info->activeActionSets == nullptr))
    return XR_ERROR_VALIDATION_FAILURE;
  if (const XrResult r = check_active_sets(*session, *info); r != XR_SUCCESS) return r;
  const XrTime now = virtual_now(*session);
  const double t_s = scenario_time_s(*session, now);
  update_tracker_connections(*session->instance, t_s);
  if (!session->input || session->input->attached.empty()) return XR_SUCCESS;
  SessionInput& input = *session->input;
  rebind(input, now);  // trackers come and go, conformance automation forces profiles

  // Only a focused session receives input (spec §11.5: XR_SESSION_NOT_FOCUSED, all inactive).
  const bool focused = session->state == XR_SESSION_STATE_FOCUSED;
  const std::vector<XrActiveActionSet> active(info->activeActionSets,
                                              info->activeActionSets + info->countActiveActionSets);
  for (auto& source : input.bound)
    source.active = focused && in_active_sets(source, active, *session->instance) &&
                    device_present(input, source.source.top_level, t_s);
  // A source bound in several active sets feeds only the highest-priority set's actions
  // (spec §11.5.1 "Action Set Priority").
  for (auto& source : input.bound) {
    if (!source.active) continue;
    for (const auto& other : input.bound)
      if (other.active && other.action->set->priority > source.action->set->priority &&
          other.source.top_level == source.source.top_level && other.source.subpath == source.source.subpath)
        source.active = false;
  }

  for (XrActionSet_T* set : input.attached) {
    for (const auto& action : set->actions) {
      auto& by_subaction = input.values[action.get()];
      std::vector<XrPath> keys{XR_NULL_PATH};
      keys.insert(keys.end(), action->subaction_paths.begin(), action->subaction_paths.end());
      for (const XrPath key : keys) {
        ActionValue next;
        for (const auto& source : input.bound)
          if (source.active && source.action == action.get() && serves(*session->instance, source, key))
            combine(next, sample(input, source, t_s), action->type);
        const ActionValue& previous = by_subaction[key];
        next.changed = next.active && previous.active && (next.x != previous.x || next.y != previous.y);
        next.last_change_time = next.changed || (next.active && !previous.active) ? now : previous.last_change_time;
        if (!next.active) next.last_change_time = 0;
        by_subaction[key] = next;
      }
    }
  }
  return focused ? XR_SUCCESS : XR_SESSION_NOT_FOCUSED;
}

namespace {

// The synced value of an action for a query, after the common checks.
XrResult synced_value(XrSession session, const XrActionStateGetInfo* info, XrActionType type, ActionValue& out) {
  if (const XrResult r = check_session(session); r != XR_SUCCESS) return r;
  if (info == nullptr || info->type != XR_TYPE_ACTION_STATE_GET_INFO) return XR_ERROR_VALIDATION_FAILURE;
  if (!valid(info->action)) return XR_ERROR_HANDLE_INVALID;
  if (const XrResult r = check_action_query(*session, *info->action, type, info->subactionPath); r != XR_SUCCESS)
    return r;
  out = ActionValue{};
  const auto& values = session->input->values;
  const auto by_action = values.find(info->action);
  if (by_action == values.end()) return XR_SUCCESS;
  const auto by_subaction = by_action->second.find(info->subactionPath);
  if (by_subaction != by_action->second.end()) out = by_subaction->second;
  return XR_SUCCESS;
}

}  // namespace

XrResult get_action_state_boolean(XrSession session, const XrActionStateGetInfo* info, XrActionStateBoolean* state) {
  std::lock_guard lock(registry().mutex);
  if (const XrResult r = check_session(session); r != XR_SUCCESS) return r;
  if (state == nullptr || state->type != XR_TYPE_ACTION_STATE_BOOLEAN) return XR_ERROR_VALIDATION_FAILURE;
  ActionValue v;
  if (const XrResult r = synced_value(session, info, XR_ACTION_TYPE_BOOLEAN_INPUT, v); r != XR_SUCCESS) return r;
  state->currentState = v.x >= press_threshold ? XR_TRUE : XR_FALSE;
  state->changedSinceLastSync = v.changed ? XR_TRUE : XR_FALSE;
  state->lastChangeTime = v.last_change_time;
  state->isActive = v.active ? XR_TRUE : XR_FALSE;
  return XR_SUCCESS;
}

XrResult get_action_state_float(XrSession session, const XrActionStateGetInfo* info, XrActionStateFloat* state) {
  std::lock_guard lock(registry().mutex);
  if (const XrResult r = check_session(session); r != XR_SUCCESS) return r;
  if (state == nullptr || state->type != XR_TYPE_ACTION_STATE_FLOAT) return XR_ERROR_VALIDATION_FAILURE;
  ActionValue v;
  if (const XrResult r = synced_value(session, info, XR_ACTION_TYPE_FLOAT_INPUT, v); r != XR_SUCCESS) return r;
  state->currentState = v.x;
  state->changedSinceLastSync = v.changed ? XR_TRUE : XR_FALSE;
  state->lastChangeTime = v.last_change_time;
  state->isActive = v.active ? XR_TRUE : XR_FALSE;
  return XR_SUCCESS;
}

XrResult get_action_state_vector2f(XrSession session, const XrActionStateGetInfo* info, XrActionStateVector2f* state) {
  std::lock_guard lock(registry().mutex);
  if (const XrResult r = check_session(session); r != XR_SUCCESS) return r;
  if (state == nullptr || state->type != XR_TYPE_ACTION_STATE_VECTOR2F) return XR_ERROR_VALIDATION_FAILURE;
  ActionValue v;
  if (const XrResult r = synced_value(session, info, XR_ACTION_TYPE_VECTOR2F_INPUT, v); r != XR_SUCCESS) return r;
  state->currentState = {v.x, v.y};
  state->changedSinceLastSync = v.changed ? XR_TRUE : XR_FALSE;
  state->lastChangeTime = v.last_change_time;
  state->isActive = v.active ? XR_TRUE : XR_FALSE;
  return XR_SUCCESS;
}

XrResult get_action_state_pose(XrSession session, const XrActionStateGetInfo* info, XrActionStatePose* state) {
  std::lock_guard lock(registry().mutex);
  if (const XrResult r = check_session(session); r != XR_SUCCESS) return r;
  if (state == nullptr || state->type != XR_TYPE_ACTION_STATE_POSE) return XR_ERROR_VALIDATION_FAILURE;
  ActionValue v;
  if (const XrResult r = synced_value(session, info, XR_ACTION_TYPE_POSE_INPUT, v); r != XR_SUCCESS) return r;
  state->isActive = v.active ? XR_TRUE : XR_FALSE;
  return XR_SUCCESS;
}

}  // namespace mesen::simxr
