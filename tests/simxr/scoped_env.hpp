// The runtime's environment variables as a test sets them: for the test's life only, so the next
// test starts from the defaults (the runtime reads them at xrCreateInstance).
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace mesen::simxr::test {

// Sets an environment variable for one test and removes it afterwards.
struct ScopedEnv {
  ScopedEnv(const char* name, const char* value) : name_(name) { EXPECT_EQ(setenv(name, value, 1), 0); }
  ~ScopedEnv() { EXPECT_EQ(unsetenv(name_), 0); }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;
  const char* name_;
};

// Writes a scenario file of this test's own (named after its suite and name, so tests never read
// each other's) and names it in MESEN_SIMXR_SCENARIO while it lives; removes the file afterwards.
struct ScopedScenario {
  explicit ScopedScenario(const std::string& toml) : path(file_path()), env("MESEN_SIMXR_SCENARIO", path.c_str()) {
    std::ofstream(path) << toml;
  }
  ~ScopedScenario() { std::filesystem::remove(path); }

  std::string path;

 private:
  static std::string file_path() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::string name = std::string("simxr_") + info->test_suite_name() + "_" + info->name() + ".toml";
    return (std::filesystem::path(::testing::TempDir()) / name).string();
  }
  ScopedEnv env;
};

// A fresh capture directory named in MESEN_SIMXR_CAPTURE_DIR while the test runs.
struct CaptureDir {
  std::filesystem::path path;
  CaptureDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "simxr_capture_XXXXXX").string();
    path = mkdtemp(pattern.data());
    EXPECT_EQ(setenv("MESEN_SIMXR_CAPTURE_DIR", path.c_str(), 1), 0);
  }
  ~CaptureDir() {
    EXPECT_EQ(unsetenv("MESEN_SIMXR_CAPTURE_DIR"), 0);
    std::filesystem::remove_all(path);
  }
  CaptureDir(const CaptureDir&) = delete;
  CaptureDir& operator=(const CaptureDir&) = delete;
};

}  // namespace mesen::simxr::test
