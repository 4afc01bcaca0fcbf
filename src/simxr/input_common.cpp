// What every part of the input system shares: the lifetime of the instance's and the session's
// input state, paths interned under the lock already held, and which device stands behind a
// top-level /user path.
#include <algorithm>

#include "api.hpp"
#include "input.hpp"

namespace mesen::simxr {

void InputDeleter::operator()(InstanceInput* input) const {
  // The instance is going (lock held): its action sets' and actions' handles go with it.
  for (auto& set : input->action_sets) {
    registry().action_sets.erase(set.get());
    for (auto& action : set->actions) registry().actions.erase(action.get());
  }
  delete input;  // owned by the instance since input_of
}

void InputDeleter::operator()(SessionInput* input) const {
  // Events about a destroyed session would hand the app a dangling handle.
  auto& events = input->instance->events;
  XrSession_T* session = input->session;
  events.erase(std::remove_if(events.begin(), events.end(),
                              [&](const XrEventDataBuffer& e) {
                                return e.type == XR_TYPE_EVENT_DATA_INTERACTION_PROFILE_CHANGED &&
                                       reinterpret_cast<const XrEventDataInteractionProfileChanged&>(e).session ==
                                           session;
                              }),
               events.end());
  delete input;  // owned by the session since input_of
}

InstanceInput& input_of(XrInstance_T& instance) {
  if (!instance.input) instance.input.reset(new InstanceInput);
  return *instance.input;
}

SessionInput& input_of(XrSession_T& session) {
  if (!session.input) {
    session.input.reset(new SessionInput);
    session.input->instance = session.instance;
    session.input->session = &session;
  }
  return *session.input;
}

XrPath intern_path(XrInstance_T& instance, std::string_view text) {
  auto& paths = instance.paths;
  const auto found = std::find(paths.begin(), paths.end(), text);
  if (found != paths.end()) return static_cast<XrPath>(found - paths.begin() + 1);
  paths.emplace_back(text);
  return static_cast<XrPath>(paths.size());
}

const std::string* path_text(const XrInstance_T& instance, XrPath path) {
  if (path == XR_NULL_PATH || path > instance.paths.size()) return nullptr;
  return &instance.paths[path - 1];
}

bool extension_on(const XrInstance_T& instance, std::string_view name) {
  return std::find(instance.enabled_extensions.begin(), instance.enabled_extensions.end(), name) !=
         instance.enabled_extensions.end();
}

bool is_top_level_user_path(const XrInstance_T& instance, std::string_view path) {
  // Spec §6.3.1 "Top level /user paths", and the extensions' own.
  static const char* const core[] = {left_hand_path, right_hand_path, "/user/head", "/user/gamepad",
                                     "/user/treadmill"};
  for (const char* p : core)
    if (path == p) return true;
  if (path == eyes_path) return extension_on(instance, XR_EXT_EYE_GAZE_INTERACTION_EXTENSION_NAME);
  if (path.starts_with(tracker_role_prefix) && extension_on(instance, XR_HTCX_VIVE_TRACKER_INTERACTION_EXTENSION_NAME)) {
    const auto role = path.substr(std::string_view(tracker_role_prefix).size());
    const auto& roles = tracker_roles();
    return std::find(roles.begin(), roles.end(), role) != roles.end();
  }
  return false;
}

std::string device_of(const XrInstance_T& instance, std::string_view top_level) {
  if (top_level == left_hand_path) return "left_controller";
  if (top_level == right_hand_path) return "right_controller";
  if (top_level == eyes_path) return instance.scenario.eye_gaze ? "eyes" : "";
  if (top_level.starts_with(tracker_role_prefix)) {
    const std::string role(top_level.substr(std::string_view(tracker_role_prefix).size()));
    for (const auto& t : instance.scenario.trackers)
      if (t.role == role) return role;
  }
  return "";
}

double scenario_time_s(const XrSession_T& session, XrTime time) {
  return static_cast<double>(time - session.clock_origin) * 1e-9;
}

bool device_present(const SessionInput& input, const std::string& top_level, double t_s) {
  const auto forced = input.overrides.active.find(top_level);
  if (forced != input.overrides.active.end() && !forced->second) return false;
  const std::string device = device_of(*input.instance, top_level);
  if (device.empty()) return false;
  if (top_level.starts_with(tracker_role_prefix)) {
    if (!input.instance->input) return false;
    for (const auto& t : input.instance->input->trackers)
      if (t.role == device) return t.connected;
    return false;
  }
  return device == "eyes" || input.instance->scenario.connected(device, t_s);
}

}  // namespace mesen::simxr
