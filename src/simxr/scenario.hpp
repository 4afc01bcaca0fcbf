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
  // MESEN_SIMXR_SCENARIO's file if set, else the defaults. On a bad file, nullopt and an error
  // that names the file, the line and what is wrong.
  static std::optional<Scenario> from_environment(std::string& error);
  static std::optional<Scenario> load(const std::string& path, std::string& error);

  std::string seat = "a";  // which performer this runtime plays ("a" or "b")
  double display_rate_hz = 90.0;
  uint32_t eye_width_px = 1512;
  uint32_t eye_height_px = 1680;
  Clock clock = Clock::virtual_frames;
  bool eye_gaze = false;            // XR_EXT_eye_gaze_interaction is offered (off by default)
  int64_t stop_after_frames = -1;   // STOPPING after this many frames, or -1
  int64_t capture_every_frames = 0;  // capture every Nth projection layer, 0 = off
  std::string capture_dir;          // where captured frames go ("" = MESEN_SIMXR_CAPTURE_DIR only)
  std::vector<TrackerSpec> trackers;

  XrDuration display_period_ns() const;

  // Pose of a device at t; unknown devices are at the stage origin.
  DevicePose pose(std::string_view device, double t_s) const;
  // Whether a device is connected at t (tracker disconnect/reconnect events; hmd and controllers
  // are always connected unless the scenario says otherwise).
  bool connected(std::string_view device, double t_s) const;
  // Value of an input component at t, from the scripted presses: component is the path under
  // the device's user path as the Vive controller profile names it, e.g. "trigger/value",
  // "trigger/click", "squeeze/click", "menu/click", "trackpad/x", "trackpad/click". 0 when idle.
  float input(std::string_view device, std::string_view component, double t_s) const;
  // Where the eyes look at t, as the pose of the gaze in stage (XR_EXT_eye_gaze_interaction).
  DevicePose eye_gaze_pose(double t_s) const;
  // Time of the first session-loss event (XR_SESSION_STATE_LOSS_PENDING), if any.
  std::optional<double> session_loss_at_s() const;

  struct Impl;  // motions and events, defined in scenario.cpp

 private:
  std::shared_ptr<const Impl> impl_;
};

}  // namespace mesen::simxr
