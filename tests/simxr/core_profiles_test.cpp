// Every interaction profile of the OpenXR 1.0 core (spec §6.4 "Interaction Profile Paths"),
// written out here from the spec's lists, independently of the runtime's tables: each of its
// paths is accepted by xrSuggestInteractionProfileBindings on its own and all together, and a
// path the profile does not list is XR_ERROR_PATH_UNSUPPORTED.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "input_client.hpp"
#include "loader_client.hpp"

namespace mesen::simxr::test {
namespace {

struct CoreProfile {
  const char* path;
  std::vector<std::string> user_paths;
  std::vector<std::string> components;  // on every user path
  std::vector<std::string> left_only;   // on /user/hand/left only
  std::vector<std::string> right_only;  // on /user/hand/right only
};

const std::vector<std::string> hands{"/user/hand/left", "/user/hand/right"};

const std::vector<CoreProfile>& core_profiles() {
  static const std::vector<CoreProfile> profiles{
      {"/interaction_profiles/khr/simple_controller",
       hands,
       {"/input/select/click", "/input/menu/click", "/input/grip/pose", "/input/aim/pose", "/output/haptic"}},
      {"/interaction_profiles/google/daydream_controller",
       hands,
       {"/input/select/click", "/input/trackpad/x", "/input/trackpad/y", "/input/trackpad/click",
        "/input/trackpad/touch", "/input/grip/pose", "/input/aim/pose"}},
      {"/interaction_profiles/htc/vive_controller",
       hands,
       {"/input/system/click", "/input/squeeze/click", "/input/menu/click", "/input/trigger/click",
        "/input/trigger/value", "/input/trackpad/x", "/input/trackpad/y", "/input/trackpad/click",
        "/input/trackpad/touch", "/input/grip/pose", "/input/aim/pose", "/output/haptic"}},
      {"/interaction_profiles/htc/vive_pro",
       {"/user/head"},
       {"/input/system/click", "/input/volume_up/click", "/input/volume_down/click", "/input/mute_mic/click"}},
      {"/interaction_profiles/microsoft/motion_controller",
       hands,
       {"/input/menu/click", "/input/squeeze/click", "/input/trigger/value", "/input/thumbstick/x",
        "/input/thumbstick/y", "/input/thumbstick/click", "/input/trackpad/x", "/input/trackpad/y",
        "/input/trackpad/click", "/input/trackpad/touch", "/input/grip/pose", "/input/aim/pose", "/output/haptic"}},
      {"/interaction_profiles/microsoft/xbox_controller",
       {"/user/gamepad"},
       {"/input/menu/click",           "/input/view/click",           "/input/a/click",
        "/input/b/click",              "/input/x/click",              "/input/y/click",
        "/input/dpad_down/click",      "/input/dpad_right/click",     "/input/dpad_up/click",
        "/input/dpad_left/click",      "/input/shoulder_left/click",  "/input/shoulder_right/click",
        "/input/thumbstick_left/click", "/input/thumbstick_right/click", "/input/trigger_left/value",
        "/input/trigger_right/value",  "/input/thumbstick_left/x",    "/input/thumbstick_left/y",
        "/input/thumbstick_right/x",   "/input/thumbstick_right/y",   "/output/haptic_left",
        "/output/haptic_right",        "/output/haptic_left_trigger", "/output/haptic_right_trigger"}},
      {"/interaction_profiles/oculus/go_controller",
       hands,
       {"/input/system/click", "/input/trigger/click", "/input/back/click", "/input/trackpad/x", "/input/trackpad/y",
        "/input/trackpad/click", "/input/trackpad/touch", "/input/grip/pose", "/input/aim/pose"}},
      {"/interaction_profiles/oculus/touch_controller",
       hands,
       {"/input/squeeze/value", "/input/trigger/value", "/input/trigger/touch", "/input/thumbstick/x",
        "/input/thumbstick/y", "/input/thumbstick/click", "/input/thumbstick/touch", "/input/thumbrest/touch",
        "/input/grip/pose", "/input/aim/pose", "/output/haptic"},
       {"/input/x/click", "/input/x/touch", "/input/y/click", "/input/y/touch", "/input/menu/click"},
       {"/input/a/click", "/input/a/touch", "/input/b/click", "/input/b/touch", "/input/system/click"}},
      {"/interaction_profiles/valve/index_controller",
       hands,
       {"/input/system/click", "/input/system/touch", "/input/a/click", "/input/a/touch", "/input/b/click",
        "/input/b/touch", "/input/squeeze/value", "/input/squeeze/force", "/input/trigger/click",
        "/input/trigger/value", "/input/trigger/touch", "/input/thumbstick/x", "/input/thumbstick/y",
        "/input/thumbstick/click", "/input/thumbstick/touch", "/input/trackpad/x", "/input/trackpad/y",
        "/input/trackpad/force", "/input/trackpad/touch", "/input/grip/pose", "/input/aim/pose", "/output/haptic"}},
  };
  return profiles;
}

// Every full binding path of a profile.
std::vector<std::string> binding_paths(const CoreProfile& p) {
  std::vector<std::string> paths;
  for (const auto& user : p.user_paths)
    for (const auto& c : p.components) paths.push_back(user + c);
  for (const auto& c : p.left_only) paths.push_back("/user/hand/left" + c);
  for (const auto& c : p.right_only) paths.push_back("/user/hand/right" + c);
  return paths;
}

// One action of each type, with no subaction paths (so any top-level path may bind to it).
struct TypedActions {
  explicit TypedActions(XrInstance instance) {
    const XrActionSet set = make_action_set(instance, "profiles", "Profiles");
    boolean = make_action(set, "boolean", XR_ACTION_TYPE_BOOLEAN_INPUT, {});
    value = make_action(set, "value", XR_ACTION_TYPE_FLOAT_INPUT, {});
    pose = make_action(set, "pose", XR_ACTION_TYPE_POSE_INPUT, {});
    haptic = make_action(set, "haptic", XR_ACTION_TYPE_VIBRATION_OUTPUT, {});
  }
  // The action of the type the component is read as.
  XrAction for_path(const std::string& binding) const {
    const std::string last = binding.substr(binding.rfind('/') + 1);
    if (last == "pose") return pose;
    if (binding.find("/output/") != std::string::npos) return haptic;
    if (last == "click" || last == "touch") return boolean;
    return value;  // value, force, x, y
  }
  XrAction boolean = XR_NULL_HANDLE, value = XR_NULL_HANDLE, pose = XR_NULL_HANDLE, haptic = XR_NULL_HANDLE;
};

TEST(SimxrCoreProfiles, EveryPathOfEveryProfileIsAcceptedAloneAndTogether) {
  Client client;
  ASSERT_EQ(client.create_result, XR_SUCCESS);
  const TypedActions actions(client.instance);
  size_t accepted = 0;
  for (const CoreProfile& profile : core_profiles()) {
    const std::vector<std::string> paths = binding_paths(profile);
    std::vector<std::pair<XrAction, const char*>> all;
    for (const std::string& p : paths) {
      EXPECT_EQ(suggest(client.instance, profile.path, {{actions.for_path(p), p.c_str()}}), XR_SUCCESS)
          << profile.path << " " << p;
      all.emplace_back(actions.for_path(p), p.c_str());
      accepted += 1;
    }
    EXPECT_EQ(suggest(client.instance, profile.path, all), XR_SUCCESS) << profile.path;
  }
  EXPECT_EQ(accepted, 196u);  // the spec's lists, counted by user path
}

TEST(SimxrCoreProfiles, PathsAProfileDoesNotListAreUnsupported) {
  Client client;
  ASSERT_EQ(client.create_result, XR_SUCCESS);
  const TypedActions actions(client.instance);
  for (const CoreProfile& profile : core_profiles()) {
    const std::vector<std::string> own = binding_paths(profile);
    // Every other profile's paths that this one does not have (a Vive wand's trackpad is not a
    // Touch thumbstick; the gamepad's buttons are not on a hand; the headset's are not a gamepad's).
    size_t refused = 0;
    for (const CoreProfile& other : core_profiles()) {
      for (const std::string& p : binding_paths(other)) {
        if (std::find(own.begin(), own.end(), p) != own.end()) continue;
        EXPECT_EQ(suggest(client.instance, profile.path, {{actions.for_path(p), p.c_str()}}), XR_ERROR_PATH_UNSUPPORTED)
            << profile.path << " " << p;
        refused += 1;
      }
    }
    EXPECT_GT(refused, 0u) << profile.path;
    // A made-up component on the profile's own user path.
    const std::string made_up = profile.user_paths.front() + "/input/laser/click";
    EXPECT_EQ(suggest(client.instance, profile.path, {{actions.boolean, made_up.c_str()}}), XR_ERROR_PATH_UNSUPPORTED)
        << profile.path;
  }
}

}  // namespace
}  // namespace mesen::simxr::test
