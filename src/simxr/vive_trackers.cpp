// XR_HTCX_vive_tracker_interaction: the scenario's trackers by role, their paths, and their
// comings and goings. The extension has a connected event only; a disconnect shows as an
// XR_TYPE_EVENT_DATA_INTERACTION_PROFILE_CHANGED whose role path then has no profile.
#include "api.hpp"
#include "input.hpp"

namespace mesen::simxr {

void queue_tracker_connected(XrInstance_T& instance, const TrackerState& tracker) {
  auto& paths = input_of(instance).connected_event_paths;
  paths.push_back({XR_TYPE_VIVE_TRACKER_PATHS_HTCX, nullptr, tracker.persistent_path, tracker.role_path});
  // A deque never moves its elements on push_back: the event's pointer stays good.
  push_event(instance, XrEventDataViveTrackerConnectedHTCX{XR_TYPE_EVENT_DATA_VIVE_TRACKER_CONNECTED_HTCX, nullptr,
                                                           &paths.back()});
}

void init_input(XrInstance_T& instance) {
  if (!extension_on(instance, XR_HTCX_VIVE_TRACKER_INTERACTION_EXTENSION_NAME)) return;
  InstanceInput& input = input_of(instance);
  for (const auto& spec : instance.scenario.trackers) {
    TrackerState tracker;
    tracker.role = spec.role;
    tracker.persistent_path = intern_path(instance, tracker_serial_prefix + spec.serial);
    tracker.role_path = intern_path(instance, tracker_role_prefix + spec.role);
    // Before any session the scenario's clock stands at 0.
    tracker.connected = instance.scenario.connected(spec.role, 0.0);
    input.trackers.push_back(tracker);
    if (tracker.connected) queue_tracker_connected(instance, tracker);
  }
}

bool update_tracker_connections(XrInstance_T& instance, double t_s) {
  if (!instance.input) return false;
  bool changed = false;
  for (auto& tracker : instance.input->trackers) {
    const bool now = instance.scenario.connected(tracker.role, t_s);
    if (now == tracker.connected) continue;
    tracker.connected = now;
    changed = true;
    if (now) queue_tracker_connected(instance, tracker);
  }
  return changed;
}

void update_input_devices(XrSession_T& session) {
  const XrTime now = virtual_now(session);
  update_tracker_connections(*session.instance, scenario_time_s(session, now));
  // Controllers may come and go too (the scenario's disconnect events): profiles follow.
  if (session.input && !session.input->attached.empty()) rebind(*session.input, now);
}

XrResult enumerate_vive_tracker_paths(XrInstance instance, uint32_t capacity, uint32_t* count,
                                      XrViveTrackerPathsHTCX* paths) {
  std::lock_guard lock(registry().mutex);
  if (!valid(instance)) return XR_ERROR_HANDLE_INVALID;
  if (!extension_on(*instance, XR_HTCX_VIVE_TRACKER_INTERACTION_EXTENSION_NAME)) return XR_ERROR_FUNCTION_UNSUPPORTED;
  if (count == nullptr) return XR_ERROR_VALIDATION_FAILURE;
  std::vector<XrViveTrackerPathsHTCX> connected;
  for (const auto& t : input_of(*instance).trackers)
    if (t.connected) connected.push_back({XR_TYPE_VIVE_TRACKER_PATHS_HTCX, nullptr, t.persistent_path, t.role_path});
  for (uint32_t i = 0; capacity >= connected.size() && paths != nullptr && i < connected.size(); ++i) {
    if (paths[i].type != XR_TYPE_VIVE_TRACKER_PATHS_HTCX) return XR_ERROR_VALIDATION_FAILURE;
    connected[i].next = paths[i].next;  // the app's chain stays as it was
  }
  return fill_array(capacity, count, paths, connected);
}

}  // namespace mesen::simxr
