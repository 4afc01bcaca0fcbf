// Scenario: the defaults. (The TOML file, motions and timed events are being written.)
#include "scenario.hpp"

#include <cmath>
#include <cstdlib>

namespace mesen::simxr {

struct Scenario::Impl {};

Scenario Scenario::defaults() {
  Scenario s;
  s.trackers.push_back({"chest", "MESEN-TRK-CHEST"});
  s.impl_ = std::make_shared<Impl>();
  return s;
}

std::optional<Scenario> Scenario::from_environment(std::string& error) {
  const char* path = std::getenv("MESEN_SIMXR_SCENARIO");
  if (path == nullptr || path[0] == '\0') return defaults();
  return load(path, error);
}

std::optional<Scenario> Scenario::load(const std::string& path, std::string& error) {
  error = path + ": scenario files are not read yet";
  return std::nullopt;
}

XrDuration Scenario::display_period_ns() const {
  return static_cast<XrDuration>(std::llround(1e9 / display_rate_hz));
}

DevicePose Scenario::pose(std::string_view device, double) const {
  DevicePose p;
  if (device == "hmd") p.stage_from_device.position = {0.0f, 1.2f, 0.0f};
  if (device == "left_controller") p.stage_from_device.position = {-0.2f, 0.8f, -0.3f};
  if (device == "right_controller") p.stage_from_device.position = {0.2f, 0.8f, -0.3f};
  if (device == "chest") p.stage_from_device.position = {0.0f, 0.95f, -0.1f};
  return p;
}

bool Scenario::connected(std::string_view, double) const { return true; }

float Scenario::input(std::string_view, std::string_view, double) const { return 0.0f; }

DevicePose Scenario::eye_gaze_pose(double t_s) const { return pose("hmd", t_s); }

std::optional<double> Scenario::session_loss_at_s() const { return std::nullopt; }

}  // namespace mesen::simxr
