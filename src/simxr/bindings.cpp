// Suggested bindings, attaching action sets and the current interaction profile (spec §11.4
// "Suggested Bindings", §11.5 "Attaching Action Sets", §6.4 "Interaction Profiles"). The
// simulated person holds two Vive controllers: a hand takes the Vive profile where the app
// suggested it, else the simple controller the runtime emulates on a Vive controller (trigger
// click as select), else none. Trackers take the tracker profile, the eyes the eye gaze one.
#include <algorithm>

#include "api.hpp"
#include "input.hpp"

namespace mesen::simxr {
namespace {

// The profiles a device can drive, best first; conformance automation may force one.
std::vector<std::string> profiles_for(const SessionInput& input, const std::string& top_level) {
  const auto forced = input.overrides.forced_profile.find(top_level);
  if (forced != input.overrides.forced_profile.end()) {
    if (const std::string* text = path_text(*input.instance, forced->second)) return {*text};
  }
  if (top_level == left_hand_path || top_level == right_hand_path)
    return {vive_controller_profile, simple_controller_profile};
  if (top_level == eyes_path) return {eye_gaze_profile};
  return {vive_tracker_profile};
}

// The top-level paths behind which the scenario has a device.
std::vector<std::string> device_paths(const XrInstance_T& instance) {
  std::vector<std::string> paths{left_hand_path, right_hand_path};
  if (extension_on(instance, XR_EXT_EYE_GAZE_INTERACTION_EXTENSION_NAME)) paths.emplace_back(eyes_path);
  if (extension_on(instance, XR_HTCX_VIVE_TRACKER_INTERACTION_EXTENSION_NAME))
    for (const auto& t : instance.scenario.trackers) paths.push_back(tracker_role_prefix + t.role);
  return paths;
}

bool suggests_for(const SessionInput& input, const InteractionProfile& profile, XrPath profile_path,
                  const std::string& top_level) {
  const auto found = input.suggested.find(profile_path);
  if (found == input.suggested.end()) return false;
  for (const auto& b : found->second) {
    std::string tl, subpath;
    const std::string* text = path_text(*input.instance, b.binding);
    if (text != nullptr && split_binding(profile, *text, tl, subpath) && tl == top_level) return true;
  }
  return false;
}

void queue_profile_changed(SessionInput& input) {
  push_event(*input.instance,
             XrEventDataInteractionProfileChanged{XR_TYPE_EVENT_DATA_INTERACTION_PROFILE_CHANGED, nullptr, input.session});
}

}  // namespace

void rebind(SessionInput& input, XrTime now) {
  XrInstance_T& instance = *input.instance;
  const double t_s = scenario_time_s(*input.session, now);
  std::map<std::string, XrPath> chosen;
  for (const auto& top_level : device_paths(instance)) {
    if (!device_present(input, top_level, t_s)) continue;
    for (const auto& name : profiles_for(input, top_level)) {
      const InteractionProfile* profile = find_profile(name);
      const XrPath path = intern_path(instance, name);
      if (profile != nullptr && suggests_for(input, *profile, path, top_level)) {
        chosen[top_level] = path;
        break;
      }
    }
  }
  // The bindings follow from the profiles alone (the suggestions are fixed at attach), so they
  // are rebuilt, and the sources' active flags of the last sync lost, only when one changed.
  if (chosen == input.current_profile) return;
  queue_profile_changed(input);
  input.current_profile = std::move(chosen);

  input.bound.clear();
  for (const auto& [top_level, profile_path] : input.current_profile) {
    const InteractionProfile& profile = *find_profile(*path_text(instance, profile_path));
    const XrPath top_level_path = intern_path(instance, top_level);
    for (const auto& b : input.suggested[profile_path]) {
      std::string tl, subpath;
      if (!split_binding(profile, *path_text(instance, b.binding), tl, subpath) || tl != top_level) continue;
      const auto& subactions = b.action->subaction_paths;
      // An action with subaction paths is only ever bound below them (spec §11.3).
      if (!subactions.empty() && std::find(subactions.begin(), subactions.end(), top_level_path) == subactions.end())
        continue;
      if (auto resolved = resolve_binding(profile, tl, subpath, b.action->type))
        input.bound.push_back({b.action, profile_path, *resolved, false});
    }
  }
}

XrResult suggest_interaction_profile_bindings(XrInstance instance, const XrInteractionProfileSuggestedBinding* info) {
  std::lock_guard lock(registry().mutex);
  if (!valid(instance)) return XR_ERROR_HANDLE_INVALID;
  if (info == nullptr || info->type != XR_TYPE_INTERACTION_PROFILE_SUGGESTED_BINDING ||
      info->countSuggestedBindings == 0 || info->suggestedBindings == nullptr)
    return XR_ERROR_VALIDATION_FAILURE;
  const std::string* profile_text = path_text(*instance, info->interactionProfile);
  if (profile_text == nullptr) return XR_ERROR_PATH_INVALID;
  const InteractionProfile* profile = find_profile(*profile_text);
  if (profile == nullptr || (profile->extension != nullptr && !extension_on(*instance, profile->extension)))
    return XR_ERROR_PATH_UNSUPPORTED;
  const std::vector<XrActionSuggestedBinding> bindings(info->suggestedBindings,
                                                       info->suggestedBindings + info->countSuggestedBindings);
  for (const auto& b : bindings)
    if (!valid(b.action) || b.action->set->instance != instance) return XR_ERROR_HANDLE_INVALID;
  for (const auto& b : bindings)
    if (b.action->set->attached) return XR_ERROR_ACTIONSETS_ALREADY_ATTACHED;
  for (const auto& b : bindings) {
    const std::string* text = path_text(*instance, b.binding);
    if (text == nullptr) return XR_ERROR_PATH_INVALID;
    std::string top_level, subpath;
    if (!split_binding(*profile, *text, top_level, subpath)) return XR_ERROR_PATH_UNSUPPORTED;
  }
  input_of(*instance).suggested[info->interactionProfile] = bindings;  // replaces earlier ones (spec)
  return XR_SUCCESS;
}

XrResult attach_session_action_sets(XrSession session, const XrSessionActionSetsAttachInfo* info) {
  std::lock_guard lock(registry().mutex);
  if (const XrResult r = check_session(session); r != XR_SUCCESS) return r;
  if (info == nullptr || info->type != XR_TYPE_SESSION_ACTION_SETS_ATTACH_INFO || info->countActionSets == 0 ||
      info->actionSets == nullptr)
    return XR_ERROR_VALIDATION_FAILURE;
  for (uint32_t i = 0; i < info->countActionSets; ++i) {
    XrActionSet_T* set = info->actionSets[i];
    if (!valid(set) || set->instance != session->instance) return XR_ERROR_HANDLE_INVALID;
  }
  SessionInput& input = input_of(*session);
  if (!input.attached.empty()) return XR_ERROR_ACTIONSETS_ALREADY_ATTACHED;
  for (uint32_t i = 0; i < info->countActionSets; ++i) {
    XrActionSet_T* set = info->actionSets[i];
    if (std::find(input.attached.begin(), input.attached.end(), set) != input.attached.end()) continue;
    set->attached = true;
    input.attached.push_back(set);
  }
  // Bindings are fixed at attach (spec §11.5): only those of the attached sets' actions count.
  for (const auto& [profile, bindings] : input_of(*session->instance).suggested) {
    auto& kept = input.suggested[profile];
    for (const auto& b : bindings)
      if (b.action->set->attached &&
          std::find(input.attached.begin(), input.attached.end(), b.action->set) != input.attached.end())
        kept.push_back(b);
  }
  rebind(input, virtual_now(*session));
  return XR_SUCCESS;
}

XrResult get_current_interaction_profile(XrSession session, XrPath top_level_user_path,
                                         XrInteractionProfileState* state) {
  std::lock_guard lock(registry().mutex);
  if (const XrResult r = check_session(session); r != XR_SUCCESS) return r;
  if (state == nullptr || state->type != XR_TYPE_INTERACTION_PROFILE_STATE) return XR_ERROR_VALIDATION_FAILURE;
  const std::string* text = path_text(*session->instance, top_level_user_path);
  if (text == nullptr) return XR_ERROR_PATH_INVALID;
  if (!session->input || session->input->attached.empty()) return XR_ERROR_ACTIONSET_NOT_ATTACHED;
  if (!is_top_level_user_path(*session->instance, *text)) return XR_ERROR_PATH_UNSUPPORTED;
  const auto found = session->input->current_profile.find(*text);
  state->interactionProfile = found == session->input->current_profile.end() ? XR_NULL_PATH : found->second;
  return XR_SUCCESS;
}

}  // namespace mesen::simxr
