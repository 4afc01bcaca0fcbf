// The input system's objects (spec §11 "Input and Haptics"): action sets and actions (owned by
// the instance), and a session's attached sets, bindings and synced action states. Shared by
// actions.cpp, action_state.cpp, action_spaces.cpp, vive_trackers.cpp and
// conformance_automation.cpp; every function here expects registry().mutex held.
#pragma once

#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "interaction_profiles.hpp"
#include "runtime.hpp"

struct XrAction_T {
  XrActionSet_T* set = nullptr;
  std::string name;
  std::string localized_name;
  XrActionType type = XR_ACTION_TYPE_BOOLEAN_INPUT;
  std::vector<XrPath> subaction_paths;
  bool destroyed = false;  // the handle is gone; an attached session still reads the action
};

struct XrActionSet_T {
  XrInstance_T* instance = nullptr;
  std::string name;
  std::string localized_name;
  uint32_t priority = 0;
  // Owned here until the instance goes: xrDestroyAction* only ends the handles, since attached
  // sessions and action spaces keep using the actions (spec §11.2 "xrDestroyAction").
  std::vector<std::unique_ptr<XrAction_T>> actions;
  bool attached = false;  // ever included in xrAttachSessionActionSets: no more actions
  bool destroyed = false;
};

namespace mesen::simxr {

struct TrackerState {
  std::string role;  // "chest"; the scenario's device name
  XrPath persistent_path = XR_NULL_PATH;
  XrPath role_path = XR_NULL_PATH;
  bool connected = false;
};

struct InstanceInput {
  std::vector<std::unique_ptr<XrActionSet_T>> action_sets;
  std::map<XrPath, std::vector<XrActionSuggestedBinding>> suggested;  // by interaction profile
  std::vector<TrackerState> trackers;
  // What XrEventDataViveTrackerConnectedHTCX::paths points at: the runtime's memory, kept for
  // the instance's life so that an event's paths stay valid after any later xrPollEvent.
  std::deque<XrViveTrackerPathsHTCX> connected_event_paths;
};

// One suggested binding as bound for a session's current profile.
struct BoundSource {
  XrAction_T* action = nullptr;
  XrPath profile = XR_NULL_PATH;
  ResolvedBinding source;
  bool active = false;  // at the last xrSyncActions
};

struct ActionValue {
  bool active = false;
  float x = 0.0f;  // bool as 0/1, float, vector2f x
  float y = 0.0f;
  bool changed = false;
  XrTime last_change_time = 0;
};

// The device values set through XR_EXT_conformance_automation, by full input source path.
struct DeviceOverrides {
  std::map<std::string, float> values;   // "/user/hand/left/input/select/click" → 1
  std::map<std::string, XrPosef> poses;  // "/user/hand/left/input/grip/pose" → stage_from_source
  std::map<std::string, bool> active;    // top-level path → active (absent: the scenario decides)
  std::map<std::string, XrPath> forced_profile;  // top-level path → profile it behaves as
};

struct HapticRecord {
  XrAction_T* action = nullptr;
  XrPath subaction_path = XR_NULL_PATH;
  XrHapticVibration vibration{XR_TYPE_HAPTIC_VIBRATION};
  bool stopped = false;
  int64_t count = 0;  // xrApplyHapticFeedback calls that reached a device
};

struct SessionInput {
  XrInstance_T* instance = nullptr;
  XrSession_T* session = nullptr;
  std::vector<XrActionSet_T*> attached;
  std::map<XrPath, std::vector<XrActionSuggestedBinding>> suggested;  // the instance's, at attach
  std::map<std::string, XrPath> current_profile;                     // top-level path → profile
  std::vector<BoundSource> bound;
  std::map<const XrAction_T*, std::map<XrPath, ActionValue>> values;  // by subaction path (NULL: all)
  DeviceOverrides overrides;
  HapticRecord last_haptic;
};

// Created on first use; freed with their instance or session (the deleters in runtime.hpp).
InstanceInput& input_of(XrInstance_T& instance);
SessionInput& input_of(XrSession_T& session);

// Paths without the lock of xrStringToPath (the caller holds it).
XrPath intern_path(XrInstance_T& instance, std::string_view text);
const std::string* path_text(const XrInstance_T& instance, XrPath path);
bool extension_on(const XrInstance_T& instance, std::string_view name);

// The top-level /user paths a subaction path or xrGetCurrentInteractionProfile may name.
bool is_top_level_user_path(const XrInstance_T& instance, std::string_view path);
// The scenario's device behind a top-level path ("left_controller", "chest", "eyes"), or "".
std::string device_of(const XrInstance_T& instance, std::string_view top_level);
// Seconds since the session's clock origin (the scenario's t).
double scenario_time_s(const XrSession_T& session, XrTime time);

// Picks each top-level path's profile and binds the suggested bindings to it; queues
// XR_TYPE_EVENT_DATA_INTERACTION_PROFILE_CHANGED when a profile changed (actions.cpp).
void rebind(SessionInput& input, XrTime now);
// Whether a device is there now: connected (trackers) and not deactivated (conformance).
bool device_present(const SessionInput& input, const std::string& top_level, double t_s);
// Tracker connect/disconnect edges from the scenario at the session's now (vive_trackers.cpp);
// true when one changed.
bool update_tracker_connections(XrInstance_T& instance, double t_s);
void queue_tracker_connected(XrInstance_T& instance, const TrackerState& tracker);

// A source's value at t: the conformance override, else the scenario (action_state.cpp).
float read_value(const SessionInput& input, const std::string& top_level, const std::string& subpath, double t_s);
// A pose source in stage at t, with velocities; nullopt when its device is not tracked.
std::optional<DevicePose> read_pose(const SessionInput& input, const std::string& top_level,
                                    const std::string& subpath, double t_s);

// Any space in stage at time, with velocities; nullopt for an action space not located now
// (action_spaces.cpp).
std::optional<DevicePose> locate_in_stage(const XrSpace_T& space, XrTime time);

// Common checks of the action-state and haptic calls, in this order: the action's set is
// attached to this session, the action has the type, the subaction path is one it declared.
XrResult check_action_query(const XrSession_T& session, const XrAction_T& action, XrActionType type,
                            XrPath subaction_path);
// Whether a source serves a query for that subaction path (XR_NULL_PATH: any).
bool serves(const XrInstance_T& instance, const BoundSource& source, XrPath subaction_path);

}  // namespace mesen::simxr
