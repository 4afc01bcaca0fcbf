// The interaction profile tables of spec §6.4 "Interaction Profile Paths", all nine of the 1.0
// core (and the two extensions' profiles), and the resolution of a suggested binding to a component.
#include "interaction_profiles.hpp"

#include <algorithm>

namespace mesen::simxr {
namespace {

using Components = std::vector<ProfileComponent>;

const std::vector<std::string> both_hands{left_hand_path, right_hand_path};
const std::vector<std::string> head{"/user/head"};
const std::vector<std::string> gamepad{"/user/gamepad"};

std::vector<std::string> tracker_role_paths() {
  std::vector<std::string> paths;
  for (const auto& role : tracker_roles()) paths.push_back(tracker_role_prefix + role);
  return paths;
}

std::vector<InteractionProfile> make_profiles() {
  std::vector<InteractionProfile> p;
  p.push_back({simple_controller_profile, "Simple Controller", nullptr, both_hands,
               Components{{"input/select/click"}, {"input/menu/click"}, {"input/grip/pose"}, {"input/aim/pose"},
                          {"output/haptic"}}});
  p.push_back({vive_controller_profile, "Vive Controller", nullptr, both_hands,
               Components{{"input/system/click"}, {"input/squeeze/click"}, {"input/menu/click"},
                          {"input/trigger/click"}, {"input/trigger/value"}, {"input/trackpad/x"},
                          {"input/trackpad/y"}, {"input/trackpad/click"}, {"input/trackpad/touch"},
                          {"input/grip/pose"}, {"input/aim/pose"}, {"output/haptic"}}});
  p.push_back({"/interaction_profiles/google/daydream_controller", "Daydream Controller", nullptr, both_hands,
               Components{{"input/select/click"}, {"input/trackpad/x"}, {"input/trackpad/y"},
                          {"input/trackpad/click"}, {"input/trackpad/touch"}, {"input/grip/pose"},
                          {"input/aim/pose"}}});
  p.push_back({"/interaction_profiles/htc/vive_pro", "Vive Pro", nullptr, head,
               Components{{"input/system/click"}, {"input/volume_up/click"}, {"input/volume_down/click"},
                          {"input/mute_mic/click"}}});
  p.push_back({"/interaction_profiles/microsoft/xbox_controller", "Xbox Controller", nullptr, gamepad,
               Components{{"input/menu/click"},           {"input/view/click"},
                          {"input/a/click"},              {"input/b/click"},
                          {"input/x/click"},              {"input/y/click"},
                          {"input/dpad_down/click"},      {"input/dpad_right/click"},
                          {"input/dpad_up/click"},        {"input/dpad_left/click"},
                          {"input/shoulder_left/click"},  {"input/shoulder_right/click"},
                          {"input/thumbstick_left/click"}, {"input/thumbstick_right/click"},
                          {"input/trigger_left/value"},   {"input/trigger_right/value"},
                          {"input/thumbstick_left/x"},    {"input/thumbstick_left/y"},
                          {"input/thumbstick_right/x"},   {"input/thumbstick_right/y"},
                          {"output/haptic_left"},         {"output/haptic_right"},
                          {"output/haptic_left_trigger"}, {"output/haptic_right_trigger"}}});
  p.push_back({"/interaction_profiles/oculus/go_controller", "Oculus Go Controller", nullptr, both_hands,
               Components{{"input/system/click"}, {"input/trigger/click"}, {"input/back/click"},
                          {"input/trackpad/x"}, {"input/trackpad/y"}, {"input/trackpad/click"},
                          {"input/trackpad/touch"}, {"input/grip/pose"}, {"input/aim/pose"}}});
  p.push_back({"/interaction_profiles/oculus/touch_controller", "Oculus Touch Controller", nullptr, both_hands,
               Components{{"input/x/click", OnlyOn::left},     {"input/x/touch", OnlyOn::left},
                          {"input/y/click", OnlyOn::left},     {"input/y/touch", OnlyOn::left},
                          {"input/menu/click", OnlyOn::left},  {"input/a/click", OnlyOn::right},
                          {"input/a/touch", OnlyOn::right},    {"input/b/click", OnlyOn::right},
                          {"input/b/touch", OnlyOn::right},    {"input/system/click", OnlyOn::right},
                          {"input/squeeze/value"},             {"input/trigger/value"},
                          {"input/trigger/touch"},             {"input/thumbstick/x"},
                          {"input/thumbstick/y"},              {"input/thumbstick/click"},
                          {"input/thumbstick/touch"},          {"input/thumbrest/touch"},
                          {"input/grip/pose"},                 {"input/aim/pose"},
                          {"output/haptic"}}});
  p.push_back({"/interaction_profiles/valve/index_controller", "Index Controller", nullptr, both_hands,
               Components{{"input/system/click"},     {"input/system/touch"},    {"input/a/click"},
                          {"input/a/touch"},          {"input/b/click"},         {"input/b/touch"},
                          {"input/squeeze/value"},    {"input/squeeze/force"},   {"input/trigger/click"},
                          {"input/trigger/value"},    {"input/trigger/touch"},   {"input/thumbstick/x"},
                          {"input/thumbstick/y"},     {"input/thumbstick/click"}, {"input/thumbstick/touch"},
                          {"input/trackpad/x"},       {"input/trackpad/y"},      {"input/trackpad/force"},
                          {"input/trackpad/touch"},   {"input/grip/pose"},       {"input/aim/pose"},
                          {"output/haptic"}}});
  p.push_back({"/interaction_profiles/microsoft/motion_controller", "Mixed Reality Motion Controller", nullptr,
               both_hands,
               Components{{"input/menu/click"}, {"input/squeeze/click"}, {"input/trigger/value"},
                          {"input/thumbstick/x"}, {"input/thumbstick/y"}, {"input/thumbstick/click"},
                          {"input/trackpad/x"}, {"input/trackpad/y"}, {"input/trackpad/click"},
                          {"input/trackpad/touch"}, {"input/grip/pose"}, {"input/aim/pose"}, {"output/haptic"}}});
  p.push_back({vive_tracker_profile, "Vive Tracker", "XR_HTCX_vive_tracker_interaction", tracker_role_paths(),
               Components{{"input/system/click"}, {"input/squeeze/click"}, {"input/menu/click"},
                          {"input/trigger/click"}, {"input/trigger/value"}, {"input/trackpad/x"},
                          {"input/trackpad/y"}, {"input/trackpad/click"}, {"input/trackpad/touch"},
                          {"input/grip/pose"}, {"output/haptic"}}});
  p.push_back({eye_gaze_profile, "Eye Gaze", "XR_EXT_eye_gaze_interaction", {eyes_path},
               Components{{"input/gaze_ext/pose"}}});
  return p;
}

bool applies(const ProfileComponent& c, const std::string& top_level) {
  if (c.only_on == OnlyOn::left) return top_level == left_hand_path;
  if (c.only_on == OnlyOn::right) return top_level == right_hand_path;
  return true;
}

bool has(const InteractionProfile& profile, const std::string& top_level, const std::string& subpath) {
  return std::any_of(profile.components.begin(), profile.components.end(), [&](const ProfileComponent& c) {
    return applies(c, top_level) && subpath == c.subpath;
  });
}

// "input/trigger": an identifier with no component (two elements below the top-level path).
bool is_identifier(const std::string& subpath) { return std::count(subpath.begin(), subpath.end(), '/') == 1; }

std::string last_element(const std::string& subpath) { return subpath.substr(subpath.rfind('/') + 1); }

}  // namespace

const std::vector<std::string>& tracker_roles() {
  static const std::vector<std::string> roles{"handheld_object", "left_foot",  "right_foot", "left_shoulder",
                                              "right_shoulder",  "left_elbow", "right_elbow", "left_knee",
                                              "right_knee",      "waist",      "chest",       "camera",
                                              "keyboard"};
  return roles;
}

const std::vector<InteractionProfile>& interaction_profiles() {
  static const std::vector<InteractionProfile> profiles = make_profiles();
  return profiles;
}

const InteractionProfile* find_profile(std::string_view path) {
  for (const auto& p : interaction_profiles())
    if (path == p.path) return &p;
  return nullptr;
}

bool split_binding(const InteractionProfile& profile, std::string_view binding, std::string& top_level,
                   std::string& subpath) {
  for (const auto& tl : profile.top_level_paths) {
    if (binding.size() <= tl.size() + 1 || binding.substr(0, tl.size()) != tl || binding[tl.size()] != '/') continue;
    const std::string rest(binding.substr(tl.size() + 1));
    if (has(profile, tl, rest)) {
      top_level = tl;
      subpath = rest;
      return true;
    }
    // Short form: the identifier alone stands for its components (spec §6.3.2).
    if (!is_identifier(rest)) continue;
    const bool some_component = std::any_of(profile.components.begin(), profile.components.end(),
                                            [&](const ProfileComponent& c) {
                                              return applies(c, tl) && std::string_view(c.subpath).starts_with(rest + "/");
                                            });
    if (some_component) {
      top_level = tl;
      subpath = rest;
      return true;
    }
  }
  return false;
}

std::optional<ResolvedBinding> resolve_binding(const InteractionProfile& profile, const std::string& top_level,
                                               const std::string& subpath, XrActionType type) {
  const auto component = [&](const std::string& path, Conversion conversion) -> std::optional<ResolvedBinding> {
    if (!has(profile, top_level, path)) return std::nullopt;
    return ResolvedBinding{top_level, path, conversion};
  };
  if (is_identifier(subpath)) {
    // The runtime picks the component the action type reads best (spec §6.3.2).
    const auto first_of = [&](std::initializer_list<std::pair<const char*, Conversion>> choices) {
      for (const auto& [name, conversion] : choices)
        if (auto r = component(subpath + "/" + name, conversion)) return r;
      return std::optional<ResolvedBinding>{};
    };
    switch (type) {
      case XR_ACTION_TYPE_BOOLEAN_INPUT:
        return first_of({{"click", Conversion::direct}, {"value", Conversion::threshold},
                         {"force", Conversion::threshold}, {"touch", Conversion::direct}});
      case XR_ACTION_TYPE_FLOAT_INPUT:
        return first_of({{"value", Conversion::direct}, {"force", Conversion::direct},
                         {"click", Conversion::to_float}, {"touch", Conversion::to_float}});
      case XR_ACTION_TYPE_VECTOR2F_INPUT:
        if (has(profile, top_level, subpath + "/x") && has(profile, top_level, subpath + "/y"))
          return ResolvedBinding{top_level, subpath, Conversion::vector2};
        return std::nullopt;
      case XR_ACTION_TYPE_POSE_INPUT:
        return component(subpath + "/pose", Conversion::direct);
      case XR_ACTION_TYPE_VIBRATION_OUTPUT:  // "output/haptic", the gamepad's "output/haptic_left", …
        return subpath.starts_with("output/") ? component(subpath, Conversion::direct) : std::nullopt;
      default:
        return std::nullopt;
    }
  }
  const std::string kind = last_element(subpath);
  const bool button = kind == "click" || kind == "touch";
  const bool scalar = kind == "value" || kind == "force" || kind == "x" || kind == "y";
  switch (type) {
    case XR_ACTION_TYPE_BOOLEAN_INPUT:
      if (button) return component(subpath, Conversion::direct);
      if (scalar) return component(subpath, Conversion::threshold);
      return std::nullopt;
    case XR_ACTION_TYPE_FLOAT_INPUT:
      if (scalar) return component(subpath, Conversion::direct);
      if (button) return component(subpath, Conversion::to_float);
      return std::nullopt;
    case XR_ACTION_TYPE_POSE_INPUT:
      return kind == "pose" ? component(subpath, Conversion::direct) : std::nullopt;
    case XR_ACTION_TYPE_VIBRATION_OUTPUT:
      return kind == "haptic" ? component(subpath, Conversion::direct) : std::nullopt;
    default:  // a vector2f action needs the identifier, not one axis
      return std::nullopt;
  }
}

}  // namespace mesen::simxr
