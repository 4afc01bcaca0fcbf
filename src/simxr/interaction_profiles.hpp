// The interaction profiles the runtime accepts suggested bindings for (spec §6.4 "Interaction
// Profile Paths"), and how a binding path resolves to one of a profile's components for an action
// of a given type (spec §6.3.2 "Input subpaths": an identifier without a component).
#pragma once

#include <openxr/openxr.h>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mesen::simxr {

inline constexpr const char* left_hand_path = "/user/hand/left";
inline constexpr const char* right_hand_path = "/user/hand/right";
inline constexpr const char* eyes_path = "/user/eyes_ext";
inline constexpr const char* tracker_role_prefix = "/user/vive_tracker_htcx/role/";
inline constexpr const char* tracker_serial_prefix = "/devices/htc/vive_tracker_htcx/serial/";

inline constexpr const char* vive_controller_profile = "/interaction_profiles/htc/vive_controller";
inline constexpr const char* simple_controller_profile = "/interaction_profiles/khr/simple_controller";
inline constexpr const char* vive_tracker_profile = "/interaction_profiles/htc/vive_tracker_htcx";
inline constexpr const char* eye_gaze_profile = "/interaction_profiles/ext/eye_gaze_interaction";

enum class OnlyOn { any, left, right };  // Oculus Touch has hand-specific buttons

struct ProfileComponent {
  const char* subpath;  // "input/trigger/value", "output/haptic"
  OnlyOn only_on = OnlyOn::any;
};

struct InteractionProfile {
  const char* path;
  const char* localized_name;  // "Vive Controller"
  const char* extension;       // nullptr: core; else offered only with it enabled
  std::vector<std::string> top_level_paths;
  std::vector<ProfileComponent> components;
};

const std::vector<InteractionProfile>& interaction_profiles();
const InteractionProfile* find_profile(std::string_view path);

// XR_HTCX_vive_tracker_interaction roles ("chest", "left_foot", …).
const std::vector<std::string>& tracker_roles();

// How a source's raw value becomes the action's value (spec §11.4 "Suggested Bindings").
enum class Conversion {
  direct,      // same kind (click → bool, value → float, pose → pose, haptic → vibration)
  threshold,   // a 1-D value read by a boolean action
  to_float,    // a click or touch read by a float action: 0 or 1
  vector2,     // an identifier with x and y read by a vector2f action
};

struct ResolvedBinding {
  std::string top_level;  // "/user/hand/left"
  std::string subpath;    // "input/trigger/click"; "input/trackpad" for a 2-D source
  Conversion conversion = Conversion::direct;
};

// Splits a binding path ("/user/hand/left/input/trigger") into the profile's top-level path and
// a subpath that names a component or, short, its identifier. False when the profile has no
// such path (XR_ERROR_PATH_UNSUPPORTED).
bool split_binding(const InteractionProfile& profile, std::string_view binding, std::string& top_level,
                   std::string& subpath);
// The component an action of this type reads through that binding, or nullopt where the types
// do not meet (a pose bound to a button): the runtime ignores such a binding.
std::optional<ResolvedBinding> resolve_binding(const InteractionProfile& profile, const std::string& top_level,
                                               const std::string& subpath, XrActionType type);

}  // namespace mesen::simxr
