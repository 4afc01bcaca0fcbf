// Scenario: the defaults, the environment's overrides, and the queries at time t (what the
// person and devices do there), answered from the motions and events the TOML reader built.
#include "scenario.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "scenario_impl.hpp"

namespace mesen::simxr {
namespace {

Motion still_at(Vec3 position) {
  Motion m;
  m.base.position = position;
  return m;
}

// MESEN_SIMXR_EXIT_AFTER_FRAMES and friends: a positive count, or an error naming the variable.
bool parse_positive_count(const char* name, const char* text, int64_t& count, std::string& error) {
  const std::string_view s(text);
  int64_t value = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc{} || end != s.data() + s.size() || value <= 0) {
    error = std::string(name) + "='" + text + "' is not a positive frame count";
    return false;
  }
  count = value;
  return true;
}

bool set(const char* text) { return text != nullptr && text[0] != '\0'; }

// MESEN_SIMXR_DISPLAY_RATE_HZ: a rate the scenario file could have (10 to 500 Hz).
bool parse_rate(const char* name, const char* text, double& rate_hz, std::string& error) {
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  if (end == text || *end != '\0' || !(value >= 10.0 && value <= 500.0)) {
    error = std::string(name) + "='" + text + "' is not a display rate from 10 to 500 Hz";
    return false;
  }
  rate_hz = value;
  return true;
}

}  // namespace

std::map<std::string, Motion, std::less<>> default_motions() {
  std::map<std::string, Motion, std::less<>> motions;
  motions["hmd"] = still_at({0.0, 1.2, 0.0});
  motions["left_controller"] = still_at({-0.2, 0.8, -0.3});
  motions["right_controller"] = still_at({0.2, 0.8, -0.3});
  motions["chest"] = still_at({0.0, 0.95, -0.1});
  return motions;
}

Scenario Scenario::defaults() {
  Scenario s;
  s.trackers.push_back({"chest", "MESEN-TRK-CHEST"});
  auto impl = std::make_shared<Impl>();
  impl->motions = default_motions();
  s.impl_ = std::move(impl);
  return s;
}

std::optional<Scenario> Scenario::from_environment(std::string& error) {
  Environment env;
  env.scenario_path = std::getenv("MESEN_SIMXR_SCENARIO");
  env.exit_after_frames = std::getenv("MESEN_SIMXR_EXIT_AFTER_FRAMES");
  env.capture_dir = std::getenv("MESEN_SIMXR_CAPTURE_DIR");
  env.capture_every = std::getenv("MESEN_SIMXR_CAPTURE_EVERY_FRAMES");
  env.display_rate = std::getenv("MESEN_SIMXR_DISPLAY_RATE_HZ");
  env.clock = std::getenv("MESEN_SIMXR_CLOCK");
  return from_environment(env, error);
}

std::optional<Scenario> Scenario::from_environment(const Environment& env, std::string& error) {
  std::optional<Scenario> s = set(env.scenario_path) ? load(env.scenario_path, error) : defaults();
  if (!s) return std::nullopt;
  if (set(env.exit_after_frames) &&
      !parse_positive_count("MESEN_SIMXR_EXIT_AFTER_FRAMES", env.exit_after_frames, s->stop_after_frames, error))
    return std::nullopt;
  if (set(env.capture_dir)) s->capture_dir = env.capture_dir;
  if (set(env.capture_every) &&
      !parse_positive_count("MESEN_SIMXR_CAPTURE_EVERY_FRAMES", env.capture_every, s->capture_every_frames, error))
    return std::nullopt;
  if (set(env.display_rate) && !parse_rate("MESEN_SIMXR_DISPLAY_RATE_HZ", env.display_rate, s->display_rate_hz, error))
    return std::nullopt;
  if (set(env.clock)) {
    const std::string_view clock(env.clock);
    if (clock != "virtual" && clock != "real") {
      error = std::string("MESEN_SIMXR_CLOCK='") + env.clock + "' is not a clock: expected virtual or real";
      return std::nullopt;
    }
    s->clock = clock == "real" ? Clock::real_time : Clock::virtual_frames;
  }
  // A directory with no frame count captures one frame a second; no directory, nothing.
  if (!s->capture_dir.empty() && s->capture_every_frames <= 0)
    s->capture_every_frames = std::max<int64_t>(1, std::llround(s->display_rate_hz));
  if (s->capture_dir.empty()) s->capture_every_frames = 0;
  return s;
}

std::optional<Scenario> Scenario::load(const std::string& path, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = path + ": cannot open the scenario file (missing file? MESEN_SIMXR_SCENARIO names it)";
    return std::nullopt;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), path, error);
}

XrDuration Scenario::display_period_ns() const {
  return static_cast<XrDuration>(std::llround(1e9 / display_rate_hz));
}

DevicePose Scenario::pose(std::string_view device, double t_s) const {
  if (impl_ == nullptr) return {};
  const auto it = impl_->motions.find(device);
  if (it == impl_->motions.end()) return {};
  return evaluate(it->second, t_s);
}

bool Scenario::connected(std::string_view device, double t_s) const {
  if (impl_ == nullptr) return true;
  const auto it = impl_->connections.find(device);
  if (it == impl_->connections.end()) return true;
  bool connected = true;
  for (const ConnectionChange& change : it->second) {
    if (change.t_s > t_s) break;
    connected = change.connected;
  }
  return connected;
}

float Scenario::input(std::string_view device, std::string_view component, double t_s) const {
  if (impl_ == nullptr) return 0.0f;
  // The window that started last wins where two overlap.
  const auto& inputs = impl_->inputs;
  for (auto it = inputs.rbegin(); it != inputs.rend(); ++it) {
    if (it->device == device && it->component == component && it->start_s <= t_s && t_s < it->end_s)
      return it->value;
  }
  return 0.0f;
}

DevicePose Scenario::eye_gaze_pose(double t_s) const {
  // [devices.eyes] moves the gaze in the head's frame (still: straight ahead from the head).
  const DevicePose head = pose("hmd", t_s);
  const DevicePose eyes = pose("eyes", t_s);
  const auto vec = [](XrVector3f v) { return Vec3{v.x, v.y, v.z}; };
  const XrQuaternionf& hq = head.stage_from_device.orientation;
  const XrQuaternionf& eq = eyes.stage_from_device.orientation;
  const Quat head_q{hq.x, hq.y, hq.z, hq.w};
  const Quat eyes_q{eq.x, eq.y, eq.z, eq.w};
  const Vec3 offset_in_stage = rotate(head_q, vec(eyes.stage_from_device.position));
  const Vec3 head_w = vec(head.angular_velocity_radps);
  // Rigid composition: the gaze rides on the head and moves within it.
  DevicePose gaze;
  gaze.stage_from_device.orientation = to_xr(normalized(head_q * eyes_q));
  gaze.stage_from_device.position = to_xr(vec(head.stage_from_device.position) + offset_in_stage);
  gaze.angular_velocity_radps = to_xr(head_w + rotate(head_q, vec(eyes.angular_velocity_radps)));
  gaze.linear_velocity_mps = to_xr(vec(head.linear_velocity_mps) + cross(head_w, offset_in_stage) +
                                   rotate(head_q, vec(eyes.linear_velocity_mps)));
  return gaze;
}

std::optional<double> Scenario::session_loss_at_s() const {
  return impl_ == nullptr ? std::nullopt : impl_->session_loss_at_s;
}

const std::vector<std::string_view>& Scenario::tracker_roles() {
  // XR_HTCX_vive_tracker_interaction: /user/vive_tracker_htcx/role/<role>.
  static const std::vector<std::string_view> roles = {
      "handheld_object", "left_foot",  "right_foot",  "left_shoulder", "right_shoulder", "left_elbow", "right_elbow",
      "left_knee",       "right_knee", "waist",       "chest",         "camera",         "keyboard"};
  return roles;
}

const std::vector<std::string_view>& Scenario::button_components() {
  // /interaction_profiles/htc/vive_controller (and vive_tracker_htcx) boolean inputs.
  static const std::vector<std::string_view> components = {"system/click",   "squeeze/click",  "menu/click",
                                                           "trigger/click",  "trackpad/click", "trackpad/touch"};
  return components;
}

const std::vector<std::string_view>& Scenario::analog_components() {
  static const std::vector<std::string_view> components = {"trigger/value", "trackpad/x", "trackpad/y"};
  return components;
}

}  // namespace mesen::simxr
