// Action sets and actions (spec §11.2 "Action Sets", §11.3 "Creating Actions"): names checked
// as path elements, unique per instance (sets) or per set (actions), subaction paths only
// top-level /user paths, and no new actions once a set is attached.
#include <algorithm>
#include <cstring>

#include "api.hpp"
#include "input.hpp"

namespace mesen::simxr {
namespace {

// A name fits its array with its NUL, and is one well-formed path element (spec §11.2:
// lowercase letters, digits, '-', '_', '.'; not only dots). An empty name is NAME_INVALID; one
// that is not a well-formed path element is PATH_FORMAT_INVALID (xrCreateActionSet's and
// xrCreateAction's result codes, as the conformance suite checks them).
XrResult check_name(const char* name, size_t capacity) {
  const size_t n = strnlen(name, capacity);
  if (n == capacity) return XR_ERROR_VALIDATION_FAILURE;
  if (n == 0) return XR_ERROR_NAME_INVALID;
  bool only_dots = true;
  for (size_t i = 0; i < n; ++i) {
    const char c = name[i];
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_' || c == '.'))
      return XR_ERROR_PATH_FORMAT_INVALID;
    only_dots = only_dots && c == '.';
  }
  return only_dots ? XR_ERROR_PATH_FORMAT_INVALID : XR_SUCCESS;
}

XrResult check_localized_name(const char* name, size_t capacity) {
  const size_t n = strnlen(name, capacity);
  if (n == capacity) return XR_ERROR_VALIDATION_FAILURE;
  return n == 0 ? XR_ERROR_LOCALIZED_NAME_INVALID : XR_SUCCESS;
}

bool is_known_action_type(XrActionType t) {
  return t == XR_ACTION_TYPE_BOOLEAN_INPUT || t == XR_ACTION_TYPE_FLOAT_INPUT || t == XR_ACTION_TYPE_VECTOR2F_INPUT ||
         t == XR_ACTION_TYPE_POSE_INPUT || t == XR_ACTION_TYPE_VIBRATION_OUTPUT;
}

void forget_action(XrAction_T& action) {
  action.destroyed = true;
  registry().actions.erase(&action);
}

}  // namespace

XrResult create_action_set(XrInstance instance, const XrActionSetCreateInfo* info, XrActionSet* action_set) {
  std::lock_guard lock(registry().mutex);
  if (!valid(instance)) return XR_ERROR_HANDLE_INVALID;
  if (info == nullptr || action_set == nullptr || info->type != XR_TYPE_ACTION_SET_CREATE_INFO)
    return XR_ERROR_VALIDATION_FAILURE;
  if (const XrResult r = check_name(info->actionSetName, XR_MAX_ACTION_SET_NAME_SIZE); r != XR_SUCCESS) return r;
  if (const XrResult r = check_localized_name(info->localizedActionSetName, XR_MAX_LOCALIZED_ACTION_SET_NAME_SIZE);
      r != XR_SUCCESS)
    return r;
  auto& sets = input_of(*instance).action_sets;
  for (const auto& s : sets) {
    if (s->destroyed) continue;
    if (s->name == info->actionSetName) return XR_ERROR_NAME_DUPLICATED;
    if (s->localized_name == info->localizedActionSetName) return XR_ERROR_LOCALIZED_NAME_DUPLICATED;
  }
  auto created = std::make_unique<XrActionSet_T>();
  created->instance = instance;
  created->name = info->actionSetName;
  created->localized_name = info->localizedActionSetName;
  created->priority = info->priority;
  *action_set = created.get();
  registry().action_sets.insert(created.get());
  sets.push_back(std::move(created));
  return XR_SUCCESS;
}

XrResult destroy_action_set(XrActionSet action_set) {
  std::lock_guard lock(registry().mutex);
  if (!valid(action_set)) return XR_ERROR_HANDLE_INVALID;
  // The set's actions go with it (spec §11.2); attached sessions keep reading them.
  for (auto& action : action_set->actions)
    if (!action->destroyed) forget_action(*action);
  action_set->destroyed = true;
  registry().action_sets.erase(action_set);
  return XR_SUCCESS;
}

XrResult create_action(XrActionSet action_set, const XrActionCreateInfo* info, XrAction* action) {
  std::lock_guard lock(registry().mutex);
  if (!valid(action_set)) return XR_ERROR_HANDLE_INVALID;
  if (info == nullptr || action == nullptr || info->type != XR_TYPE_ACTION_CREATE_INFO)
    return XR_ERROR_VALIDATION_FAILURE;
  if (!is_known_action_type(info->actionType)) return XR_ERROR_VALIDATION_FAILURE;
  if (info->countSubactionPaths > 0 && info->subactionPaths == nullptr) return XR_ERROR_VALIDATION_FAILURE;
  if (action_set->attached) return XR_ERROR_ACTIONSETS_ALREADY_ATTACHED;
  if (const XrResult r = check_name(info->actionName, XR_MAX_ACTION_NAME_SIZE); r != XR_SUCCESS) return r;
  if (const XrResult r = check_localized_name(info->localizedActionName, XR_MAX_LOCALIZED_ACTION_NAME_SIZE);
      r != XR_SUCCESS)
    return r;
  const XrInstance_T& instance = *action_set->instance;
  std::vector<XrPath> subaction_paths;
  for (uint32_t i = 0; i < info->countSubactionPaths; ++i) {
    const XrPath p = info->subactionPaths[i];
    const std::string* text = path_text(instance, p);
    if (text == nullptr) return XR_ERROR_PATH_INVALID;
    // Only top-level /user paths, each once (spec §11.3 XrActionCreateInfo).
    if (!is_top_level_user_path(instance, *text)) return XR_ERROR_PATH_UNSUPPORTED;
    if (std::find(subaction_paths.begin(), subaction_paths.end(), p) != subaction_paths.end())
      return XR_ERROR_PATH_UNSUPPORTED;
    subaction_paths.push_back(p);
  }
  for (const auto& a : action_set->actions) {
    if (a->destroyed) continue;
    if (a->name == info->actionName) return XR_ERROR_NAME_DUPLICATED;
    if (a->localized_name == info->localizedActionName) return XR_ERROR_LOCALIZED_NAME_DUPLICATED;
  }
  auto created = std::make_unique<XrAction_T>();
  created->set = action_set;
  created->name = info->actionName;
  created->localized_name = info->localizedActionName;
  created->type = info->actionType;
  created->subaction_paths = std::move(subaction_paths);
  *action = created.get();
  registry().actions.insert(created.get());
  action_set->actions.push_back(std::move(created));
  return XR_SUCCESS;
}

XrResult destroy_action(XrAction action) {
  std::lock_guard lock(registry().mutex);
  if (!valid(action)) return XR_ERROR_HANDLE_INVALID;
  forget_action(*action);
  return XR_SUCCESS;
}

}  // namespace mesen::simxr
