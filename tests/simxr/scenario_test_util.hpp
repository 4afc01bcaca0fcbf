// Helpers of the scenario library's tests: scenario text in, Scenario or error out; files in a
// temporary folder for traces; poses as doubles.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "quaternion.hpp"
#include "scenario.hpp"

namespace mesen::simxr::test {

// A folder of its own per test, under GoogleTest's temporary directory, emptied when the test
// first asks for it (files of an earlier run must not leak in).
inline std::filesystem::path test_dir() {
  static std::string emptied_for;
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string name = std::string(info->test_suite_name()) + "." + info->name();
  auto dir = std::filesystem::path(::testing::TempDir()) / "simxr_scenario" / name;
  if (emptied_for != name) {
    std::filesystem::remove_all(dir);
    emptied_for = name;
  }
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

// Parses text as the file "scene.toml" in this test's folder (traces are found next to it).
inline std::optional<Scenario> parse(const std::string& text, std::string& error) {
  return Scenario::parse(text, (test_dir() / "scene.toml").string(), error);
}

// The error of a scenario that must fail ("" if it parsed).
inline std::string error_of(const std::string& text) {
  std::string error;
  if (parse(text, error)) return "";
  return error;
}

inline Vec3 position(const DevicePose& p) {
  const auto& v = p.stage_from_device.position;
  return {v.x, v.y, v.z};
}
inline Quat orientation(const DevicePose& p) {
  const auto& q = p.stage_from_device.orientation;
  return {q.x, q.y, q.z, q.w};
}
inline Vec3 linear(const DevicePose& p) {
  return {p.linear_velocity_mps.x, p.linear_velocity_mps.y, p.linear_velocity_mps.z};
}
inline Vec3 angular(const DevicePose& p) {
  return {p.angular_velocity_radps.x, p.angular_velocity_radps.y, p.angular_velocity_radps.z};
}

}  // namespace mesen::simxr::test
