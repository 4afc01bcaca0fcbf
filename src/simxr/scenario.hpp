// What the simulated person and their devices do: the scenario (a TOML file named by
// MESEN_SIMXR_SCENARIO, or the defaults). It answers questions about time t, seconds since the
// session's clock origin, and reads no clock itself: the frame loop owns time.
#pragma once

#include <openxr/openxr.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mesen::simxr {

// Devices by name: "hmd", "left_controller", "right_controller", or a Vive tracker by its role
// path's last element ("chest", "waist", "left_foot", …; XR_HTCX_vive_tracker_interaction roles).
struct DevicePose {
  XrPosef stage_from_device{{0.0f, 0.0f, 0.0f, 1.0f}, {0.0f, 0.0f, 0.0f}};
  XrVector3f linear_velocity_mps{0.0f, 0.0f, 0.0f};    // in stage coordinates
  XrVector3f angular_velocity_radps{0.0f, 0.0f, 0.0f};  // in stage coordinates
};

struct TrackerSpec {
  std::string role;    // "chest"
  std::string serial;  // persistent path /devices/htc/vive_tracker_htcx/serial/<serial>
};

enum class Clock { virtual_frames, real_time };

class Scenario {
 public:
  // The defaults: a still person seated 1.2 m above the stage floor looking down −Z, controllers
  // resting in front at waist height, one chest tracker; virtual clock, 90 Hz, 1512×1680 per eye.
  static Scenario defaults();
  // MESEN_SIMXR_SCENARIO's file if set, else the defaults, with the environment's overrides
  // (below). On a bad file or variable, nullopt and an error that names the file, the line and
  // what is wrong.
  static std::optional<Scenario> from_environment(std::string& error);
  // The variables from_environment reads (null or "" = unset), for a caller that has them.
  struct Environment {
    const char* scenario_path = nullptr;      // MESEN_SIMXR_SCENARIO
    const char* exit_after_frames = nullptr;  // MESEN_SIMXR_EXIT_AFTER_FRAMES: replaces stop_after_frames
    const char* capture_dir = nullptr;        // MESEN_SIMXR_CAPTURE_DIR: replaces capture_dir
    const char* capture_every = nullptr;      // MESEN_SIMXR_CAPTURE_EVERY_FRAMES: replaces capture.every_frames
    const char* display_rate = nullptr;       // MESEN_SIMXR_DISPLAY_RATE_HZ: replaces display.rate_hz (10…500)
    const char* clock = nullptr;              // MESEN_SIMXR_CLOCK: "virtual" or "real", replaces clock
  };
  static std::optional<Scenario> from_environment(const Environment& env, std::string& error);
  static std::optional<Scenario> load(const std::string& path, std::string& error);
  // A scenario's TOML text; path names it in messages, and relative trace files are found
  // next to it.
  static std::optional<Scenario> parse(std::string_view toml, const std::string& path, std::string& error);

  std::string source = "(defaults)";  // the file it came from
  std::string seat = "a";  // which performer this runtime plays ("a", "b", …)
  double display_rate_hz = 90.0;
  uint32_t eye_width_px = 1512;
  uint32_t eye_height_px = 1680;
  Clock clock = Clock::virtual_frames;
  uint64_t seed = 0;                // the idle motions' phases
  bool eye_gaze = false;            // XR_EXT_eye_gaze_interaction is offered (off by default)
  int64_t stop_after_frames = -1;   // STOPPING after this many frames, or -1
  // XR_KHR_visibility_mask: the lens area changes (as when the headset is refitted) at this t:
  // XrEventDataVisibilityMaskChangedKHR for each eye, and a smaller visible area from then on.
  std::optional<double> visibility_mask_change_at_s;
  // The performer recentres (as SteamVR's "reset seated position"): LOCAL moves to the head at
  // this t, announced by XrEventDataReferenceSpaceChangePending.
  std::optional<double> recenter_at_s;
  // Capture every Nth projection layer, 0 = off. After from_environment: N > 0 exactly when
  // capture_dir is set (a directory without N gets one frame a second, N = rate rounded).
  int64_t capture_every_frames = 0;
  std::string capture_dir;          // where captured frames go ("" = MESEN_SIMXR_CAPTURE_DIR only)
  std::vector<TrackerSpec> trackers;

  XrDuration display_period_ns() const;
  bool capture_enabled() const { return capture_every_frames > 0 && !capture_dir.empty(); }

  // Pose of a device at t; unknown devices are at the stage origin.
  DevicePose pose(std::string_view device, double t_s) const;
  // Whether a device is connected at t (tracker disconnect/reconnect events; hmd and controllers
  // are always connected unless the scenario says otherwise).
  bool connected(std::string_view device, double t_s) const;
  // Value of an input component at t, from the scripted presses: component is the path under
  // the device's user path as the Vive controller profile names it, e.g. "trigger/value",
  // "trigger/click", "squeeze/click", "menu/click", "trackpad/x", "trackpad/click". 0 when idle.
  // A trigger/click press also pulls trigger/value to 1, a trackpad/click press touches it.
  float input(std::string_view device, std::string_view component, double t_s) const;
  // Where the eyes look at t, as the pose of the gaze in stage (XR_EXT_eye_gaze_interaction).
  DevicePose eye_gaze_pose(double t_s) const;
  // Time of the first session-loss event (XR_SESSION_STATE_LOSS_PENDING), if any.
  std::optional<double> session_loss_at_s() const;

  // The names the scenario knows: XR_HTCX_vive_tracker_interaction's roles, and the input
  // components press and value events may name.
  static const std::vector<std::string_view>& tracker_roles();
  static const std::vector<std::string_view>& button_components();  // press: 0 or 1
  static const std::vector<std::string_view>& analog_components();  // value: trigger 0…1, trackpad −1…1

  struct Impl;  // motions and events (scenario_impl.hpp)

 private:
  std::shared_ptr<const Impl> impl_;
};

}  // namespace mesen::simxr
