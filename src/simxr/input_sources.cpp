// Which device inputs an action is bound to, and their names for the user (spec §11.8 "Input
// Action Introspection"): "Left Hand Vive Controller Trigger".
#include <algorithm>
#include <cctype>

#include "api.hpp"
#include "input.hpp"

namespace mesen::simxr {
namespace {

// "left_foot" → "Left Foot"
std::string words(std::string_view text) {
  std::string out;
  bool start = true;
  for (const char c : text) {
    if (c == '_' || c == '-') {
      out += ' ';
      start = true;
      continue;
    }
    out += start ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c;
    start = false;
  }
  return out;
}

std::string user_path_name(const std::string& top_level) {
  if (top_level == left_hand_path) return "Left Hand";
  if (top_level == right_hand_path) return "Right Hand";
  if (top_level == eyes_path) return "Eyes";
  if (top_level.starts_with(tracker_role_prefix))
    return words(std::string_view(top_level).substr(std::string_view(tracker_role_prefix).size()));
  return words(top_level.substr(top_level.rfind('/') + 1));
}

// "input/trigger/click" → "Trigger"; "output/haptic" → "Haptic"
std::string component_name(const std::string& subpath) {
  const size_t first = subpath.find('/');
  const size_t second = subpath.find('/', first + 1);
  return words(std::string_view(subpath).substr(first + 1, second == std::string::npos ? std::string::npos
                                                                                         : second - first - 1));
}

constexpr XrInputSourceLocalizedNameFlags known_flags = XR_INPUT_SOURCE_LOCALIZED_NAME_USER_PATH_BIT |
                                                        XR_INPUT_SOURCE_LOCALIZED_NAME_INTERACTION_PROFILE_BIT |
                                                        XR_INPUT_SOURCE_LOCALIZED_NAME_COMPONENT_BIT;

}  // namespace

XrResult enumerate_bound_sources_for_action(XrSession session, const XrBoundSourcesForActionEnumerateInfo* info,
                                            uint32_t capacity, uint32_t* count, XrPath* sources) {
  std::lock_guard lock(registry().mutex);
  if (const XrResult r = check_session(session); r != XR_SUCCESS) return r;
  if (info == nullptr || info->type != XR_TYPE_BOUND_SOURCES_FOR_ACTION_ENUMERATE_INFO)
    return XR_ERROR_VALIDATION_FAILURE;
  if (!valid(info->action)) return XR_ERROR_HANDLE_INVALID;
  if (const XrResult r = check_action_query(*session, *info->action, info->action->type, XR_NULL_PATH); r != XR_SUCCESS)
    return r;
  std::vector<XrPath> paths;
  for (const auto& source : session->input->bound) {
    if (source.action != info->action) continue;
    const XrPath p = intern_path(*session->instance, source.source.top_level + "/" + source.source.subpath);
    if (std::find(paths.begin(), paths.end(), p) == paths.end()) paths.push_back(p);
  }
  return fill_array(capacity, count, sources, paths);
}

XrResult get_input_source_localized_name(XrSession session, const XrInputSourceLocalizedNameGetInfo* info,
                                         uint32_t capacity, uint32_t* count, char* buffer) {
  std::lock_guard lock(registry().mutex);
  if (const XrResult r = check_session(session); r != XR_SUCCESS) return r;
  if (info == nullptr || info->type != XR_TYPE_INPUT_SOURCE_LOCALIZED_NAME_GET_INFO || info->whichComponents == 0 ||
      (info->whichComponents & ~known_flags) != 0)
    return XR_ERROR_VALIDATION_FAILURE;
  const std::string* source = path_text(*session->instance, info->sourcePath);
  if (source == nullptr) return XR_ERROR_PATH_INVALID;
  if (!session->input || session->input->attached.empty()) return XR_ERROR_ACTIONSET_NOT_ATTACHED;
  // The source belongs to the current profile of its top-level path.
  for (const auto& [top_level, profile_path] : session->input->current_profile) {
    const InteractionProfile& profile = *find_profile(*path_text(*session->instance, profile_path));
    std::string tl, subpath;
    if (!split_binding(profile, *source, tl, subpath) || tl != top_level) continue;
    std::vector<std::string> parts;
    if (info->whichComponents & XR_INPUT_SOURCE_LOCALIZED_NAME_USER_PATH_BIT) parts.push_back(user_path_name(tl));
    if (info->whichComponents & XR_INPUT_SOURCE_LOCALIZED_NAME_INTERACTION_PROFILE_BIT)
      parts.emplace_back(profile.localized_name);
    if (info->whichComponents & XR_INPUT_SOURCE_LOCALIZED_NAME_COMPONENT_BIT) parts.push_back(component_name(subpath));
    std::string name;
    for (const auto& part : parts) name += (name.empty() ? "" : " ") + part;
    return fill_string(capacity, count, buffer, name);
  }
  return XR_ERROR_PATH_UNSUPPORTED;
}

}  // namespace mesen::simxr
