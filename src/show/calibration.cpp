// Calibrating from an upright sample, and the calibration's file (TOML through toml++).
#include "mesen/show/calibration.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>
#include <glm/gtc/quaternion.hpp>

#include "mesen/avatar/pose.hpp"

namespace mesen::show {
namespace {

constexpr double kRadPerDeg = 3.14159265358979323846 / 180.0;

glm::dquat yaw_rotation(double deg) { return glm::angleAxis(deg * kRadPerDeg, glm::dvec3(0, 1, 0)); }

// The upright torso's frame on the stage: under the eyes at height_m, +Z the performer's forward
// (the stage's −Z turned by facing_yaw_deg).
gaze::Pose upright_torso(const glm::dvec3& eyes_m, double facing_yaw_deg, double height_m) {
  return {{eyes_m.x, height_m, eyes_m.z}, yaw_rotation(facing_yaw_deg) * yaw_rotation(180.0)};
}

double number(const toml::table& t, const std::string& file, std::string_view key, double low, double high) {
  const toml::node* n = t.get(key);
  if (n == nullptr) throw std::runtime_error(fmt::format("calibration '{}': '{}' is missing", file, key));
  const std::optional<double> v = n->value<double>();
  if (!v || !std::isfinite(*v) || *v < low || *v > high)
    throw std::runtime_error(fmt::format("calibration '{}' line {}: '{}' must be a number from {} to {}", file,
                                         n->source().begin.line, key, low, high));
  return *v;
}

glm::dvec3 vector3(const toml::table& t, const std::string& file, std::string_view key, double limit) {
  const toml::array* a = t.get_as<toml::array>(key);
  if (a == nullptr || a->size() != 3)
    throw std::runtime_error(fmt::format("calibration '{}': '{}' must be an array of 3 numbers", file, key));
  glm::dvec3 v;
  for (int i = 0; i < 3; ++i) {
    const std::optional<double> x = (*a)[size_t(i)].value<double>();
    if (!x || !std::isfinite(*x) || std::abs(*x) > limit)
      throw std::runtime_error(fmt::format("calibration '{}': '{}' must hold numbers within ±{}", file, key, limit));
    v[i] = *x;
  }
  return v;
}

}  // namespace

Calibration calibrate(const TrackingSample& upright) {
  if (!upright.head) throw std::invalid_argument("calibration: the headset is not tracked (look ahead, sitting upright)");
  Calibration c;
  c.eyes_stage_m = upright.head->position_m;
  const glm::dvec3 forward = upright.head->orientation * glm::dvec3(0, 0, -1);
  c.facing_yaw_deg = std::atan2(-forward.x, -forward.z) / kRadPerDeg;
  if (upright.chest) {
    const gaze::Pose torso = upright_torso(c.eyes_stage_m, c.facing_yaw_deg, upright.chest->position_m.y);
    c.tracker_in_torso = {glm::inverse(torso.orientation) * (upright.chest->position_m - torso.position_m),
                          glm::normalize(glm::inverse(torso.orientation) * upright.chest->orientation)};
  }  // else the default strap
  if (upright.left_grip && upright.right_grip)
    c.arm_span_m = glm::length(upright.left_grip->position_m - upright.right_grip->position_m);
  return c;
}

double avatar_scale(const Calibration& calibration, const avatar::AvatarModel& model) {
  if (calibration.arm_span_m <= 0.0) return 1.0;
  const int left = model.humanoid.node(avatar::HumanoidBone::leftHand), right = model.humanoid.node(avatar::HumanoidBone::rightHand);
  if (left < 0 || right < 0) return 1.0;
  const std::vector<glm::mat4> rest = avatar::rest_model_from_node(model);
  // Hand bone to hand bone is the span less the hands; a grip sits about 8 cm into each hand.
  const double avatar_span_m = glm::length(glm::vec3(rest[size_t(left)][3]) - glm::vec3(rest[size_t(right)][3])) + 2 * 0.08;
  return std::clamp(calibration.arm_span_m / avatar_span_m, 0.8, 1.25);
}

std::filesystem::path calibration_path(const std::filesystem::path& config_home, const std::string& performer) {
  const bool ok = !performer.empty() && performer.size() <= 64 && std::all_of(performer.begin(), performer.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_';
  });
  if (!ok)
    throw std::invalid_argument(fmt::format("--performer '{}': a performer's name is 1 to 64 letters, digits, '-' or '_'", performer));
  return config_home / "mesen" / "performers" / (performer + ".toml");
}

void write_calibration(const std::filesystem::path& file, const std::string& performer, const Calibration& c) {
  const auto array = [](const glm::dvec3& v) { return toml::array{v.x, v.y, v.z}; };
  const toml::table t{
      {"performer", performer},
      {"eyes_stage_m", array(c.eyes_stage_m)},
      {"facing_yaw_deg", c.facing_yaw_deg},
      {"tracker_in_torso_m", array(c.tracker_in_torso.position_m)},
      {"tracker_in_torso_quat_wxyz", toml::array{c.tracker_in_torso.orientation.w, c.tracker_in_torso.orientation.x,
                                                 c.tracker_in_torso.orientation.y, c.tracker_in_torso.orientation.z}},
      {"arm_span_m", c.arm_span_m},
  };
  std::error_code ec;
  std::filesystem::create_directories(file.parent_path(), ec);
  if (ec) throw std::runtime_error(fmt::format("calibration '{}': cannot make its folder: {}", file.string(), ec.message()));
  const std::filesystem::path temporary = file.string() + ".partial";
  {
    std::ofstream out(temporary);
    out << "# mesen performer calibration (mesen participant --calibrate)\n" << t << "\n";
    out.close();
    if (!out) throw std::runtime_error(fmt::format("calibration '{}': cannot write it", temporary.string()));
  }
  std::filesystem::rename(temporary, file, ec);
  if (ec) throw std::runtime_error(fmt::format("calibration '{}': cannot replace it: {}", file.string(), ec.message()));
}

Calibration read_calibration(const std::filesystem::path& file) {
  const std::string name = file.string();
  toml::table t;
  try {
    t = toml::parse_file(name);
  } catch (const toml::parse_error& e) {
    throw std::runtime_error(fmt::format("calibration '{}' line {}: {}", name, e.source().begin.line, e.description()));
  }
  Calibration c;
  c.eyes_stage_m = vector3(t, name, "eyes_stage_m", 10.0);
  c.facing_yaw_deg = number(t, name, "facing_yaw_deg", -180.0, 180.0);
  c.tracker_in_torso.position_m = vector3(t, name, "tracker_in_torso_m", 2.0);
  const toml::array* q = t.get_as<toml::array>("tracker_in_torso_quat_wxyz");
  glm::dvec4 wxyz{0.0};
  if (q != nullptr && q->size() == 4)
    for (int i = 0; i < 4; ++i) wxyz[i] = (*q)[size_t(i)].value<double>().value_or(NAN);
  if (q == nullptr || q->size() != 4 || !std::isfinite(glm::length(wxyz)) || std::abs(glm::length(wxyz) - 1.0) > 1e-3)
    throw std::runtime_error(fmt::format("calibration '{}': 'tracker_in_torso_quat_wxyz' must be a unit quaternion [w, x, y, z]", name));
  c.tracker_in_torso.orientation = glm::normalize(glm::dquat(wxyz[0], wxyz[1], wxyz[2], wxyz[3]));
  c.arm_span_m = number(t, name, "arm_span_m", 0.0, 3.0);
  return c;
}

}  // namespace mesen::show
