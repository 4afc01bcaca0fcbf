// XR_EXT_conformance_automation: scripted input. A value or pose set here replaces the
// scenario's for that input source of this session until set again; a device can be switched
// off, or on as a given interaction profile.
#include <algorithm>

#include "api.hpp"
#include "input.hpp"
#include "pose_math.hpp"

namespace mesen::simxr {
namespace {

// The two paths name a top-level /user path and an input source below it.
XrResult source_path(XrSession session, XrPath top_level_path, XrPath source_path, std::string& source) {
  if (const XrResult r = check_session(session); r != XR_SUCCESS) return r;
  const std::string* top_level = path_text(*session->instance, top_level_path);
  const std::string* text = path_text(*session->instance, source_path);
  if (top_level == nullptr || text == nullptr) return XR_ERROR_PATH_INVALID;
  if (!is_top_level_user_path(*session->instance, *top_level) || !text->starts_with(*top_level + "/input/"))
    return XR_ERROR_PATH_UNSUPPORTED;
  source = *text;
  return XR_SUCCESS;
}

}  // namespace

XrResult set_input_device_active(XrSession session, XrPath interaction_profile, XrPath top_level_path,
                                 XrBool32 is_active) {
  std::lock_guard lock(registry().mutex);
  if (const XrResult r = check_session(session); r != XR_SUCCESS) return r;
  const std::string* profile_text = path_text(*session->instance, interaction_profile);
  const std::string* top_level = path_text(*session->instance, top_level_path);
  if (profile_text == nullptr || top_level == nullptr) return XR_ERROR_PATH_INVALID;
  const InteractionProfile* profile = find_profile(*profile_text);
  if (profile == nullptr) return XR_ERROR_PATH_UNSUPPORTED;
  const auto& paths = profile->top_level_paths;
  if (std::find(paths.begin(), paths.end(), *top_level) == paths.end()) return XR_ERROR_PATH_UNSUPPORTED;
  SessionInput& input = input_of(*session);
  input.overrides.active[*top_level] = is_active == XR_TRUE;
  if (is_active == XR_TRUE) input.overrides.forced_profile[*top_level] = interaction_profile;
  if (!input.attached.empty()) rebind(input, virtual_now(*session));
  return XR_SUCCESS;
}

XrResult set_input_device_state_bool(XrSession session, XrPath top_level_path, XrPath input_source_path,
                                     XrBool32 state) {
  std::lock_guard lock(registry().mutex);
  std::string source;
  if (const XrResult r = source_path(session, top_level_path, input_source_path, source); r != XR_SUCCESS) return r;
  input_of(*session).overrides.values[source] = state == XR_TRUE ? 1.0f : 0.0f;
  return XR_SUCCESS;
}

XrResult set_input_device_state_float(XrSession session, XrPath top_level_path, XrPath input_source_path, float state) {
  std::lock_guard lock(registry().mutex);
  std::string source;
  if (const XrResult r = source_path(session, top_level_path, input_source_path, source); r != XR_SUCCESS) return r;
  input_of(*session).overrides.values[source] = state;
  return XR_SUCCESS;
}

XrResult set_input_device_state_vector2f(XrSession session, XrPath top_level_path, XrPath input_source_path,
                                         XrVector2f state) {
  std::lock_guard lock(registry().mutex);
  std::string source;
  if (const XrResult r = source_path(session, top_level_path, input_source_path, source); r != XR_SUCCESS) return r;
  auto& values = input_of(*session).overrides.values;
  values[source + "/x"] = state.x;  // a 2-D source reads its two axes
  values[source + "/y"] = state.y;
  return XR_SUCCESS;
}

XrResult set_input_device_location(XrSession session, XrPath top_level_path, XrPath input_source_path, XrSpace space,
                                   XrPosef pose) {
  std::lock_guard lock(registry().mutex);
  std::string source;
  if (const XrResult r = source_path(session, top_level_path, input_source_path, source); r != XR_SUCCESS) return r;
  if (!valid(space) || space->session != session) return XR_ERROR_HANDLE_INVALID;
  if (!is_unit(pose.orientation)) return XR_ERROR_POSE_INVALID;
  // The pose is given in space at the session's now and held in stage from then on.
  const auto stage_from_space = locate_in_stage(*space, virtual_now(*session));
  auto& poses = input_of(*session).overrides.poses;
  if (stage_from_space)
    poses[source] = compose(stage_from_space->stage_from_device, pose);
  else
    poses.erase(source);  // a space not located now gives no location
  return XR_SUCCESS;
}

}  // namespace mesen::simxr
