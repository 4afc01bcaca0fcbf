// Inside a Scenario: each device's motion and the timed events, as the TOML reader builds them
// and the queries of scenario.cpp read them.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "motion.hpp"
#include "scenario.hpp"

namespace mesen::simxr {

// An input held at value over [start_s, end_s).
struct InputWindow {
  std::string device;
  std::string component;
  double start_s = 0.0;
  double end_s = 0.0;
  float value = 1.0f;
};

struct ConnectionChange {
  double t_s = 0.0;
  bool connected = true;
};

struct Scenario::Impl {
  std::map<std::string, Motion, std::less<>> motions;  // by device name
  std::vector<InputWindow> inputs;                     // in order of start
  std::map<std::string, std::vector<ConnectionChange>, std::less<>> connections;  // by device, in time order
  std::optional<double> session_loss_at_s;
};

// The default motions: everything still, a seated person at the stage origin facing −Z.
std::map<std::string, Motion, std::less<>> default_motions();

}  // namespace mesen::simxr
