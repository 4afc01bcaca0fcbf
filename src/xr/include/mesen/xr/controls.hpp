// The performer's inputs as OpenXR actions: per hand the grip and aim poses, trigger (value),
// squeeze, menu, trackpad (click, x/y) and haptics, with suggested bindings for the Vive
// controller and also khr/simple, oculus/touch, valve/index and microsoft/motion, so any common
// controller works; the chest tracker (waist as fallback) through XR_HTCX_vive_tracker_interaction,
// and the eyes through XR_EXT_eye_gaze_interaction, where the runtime has them. One per session.
#pragma once

#include <openxr/openxr.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "mesen/xr/runtime.hpp"

namespace mesen::xr {

struct HandInput {
  std::optional<XrPosef> grip, aim;  // tracked poses in the base space, or none
  float trigger = 0.0f, squeeze = 0.0f;
  bool menu = false, trackpad_click = false;
  XrVector2f trackpad{0.0f, 0.0f};
};

struct ControlsState {
  std::array<HandInput, 2> hands;  // left, right
  std::optional<XrPosef> chest;    // the chest tracker, or the waist one without it
  bool chest_from_waist = false;
  std::optional<XrPosef> gaze;     // eye gaze (its −Z the gaze), base space
};

class Controls {
 public:
  // Throws XrCallError for a failing call. A profile the runtime does not know is left out and
  // said in warnings().
  Controls(const Runtime& runtime, XrSession session);
  ~Controls();
  Controls(const Controls&) = delete;
  Controls& operator=(const Controls&) = delete;

  // Per frame: xrSyncActions, then every state and pose at time in base. The result of the sync
  // (XR_SESSION_NOT_FOCUSED: nothing is read, everything reads as not tracked).
  XrResult read(XrSpace base, XrTime time, ControlsState& out);
  // A pulse on one hand (0 left, 1 right).
  XrResult vibrate(int hand, float amplitude, XrDuration duration_ns);
  // The interaction profile bound to a hand now ("/interaction_profiles/htc/vive_controller"),
  // empty when none.
  std::string profile(int hand) const;
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  XrAction make_action(const char* name, const char* localized, XrActionType type, const std::vector<XrPath>& subactions);
  std::optional<XrPosef> locate(XrSpace space, XrSpace base, XrTime time) const;

  const Runtime& runtime_;
  XrSession session_;
  XrActionSet set_ = XR_NULL_HANDLE;
  std::array<XrPath, 2> hand_paths_{};
  XrAction grip_ = XR_NULL_HANDLE, aim_ = XR_NULL_HANDLE, trigger_ = XR_NULL_HANDLE, squeeze_ = XR_NULL_HANDLE,
           menu_ = XR_NULL_HANDLE, trackpad_click_ = XR_NULL_HANDLE, trackpad_ = XR_NULL_HANDLE,
           haptic_ = XR_NULL_HANDLE, tracker_ = XR_NULL_HANDLE, gaze_ = XR_NULL_HANDLE;
  std::array<XrSpace, 2> grip_spaces_{}, aim_spaces_{};
  XrPath chest_path_ = XR_NULL_PATH, waist_path_ = XR_NULL_PATH;
  XrSpace chest_space_ = XR_NULL_HANDLE, waist_space_ = XR_NULL_HANDLE, gaze_space_ = XR_NULL_HANDLE;
  std::vector<std::string> warnings_;
};

}  // namespace mesen::xr
