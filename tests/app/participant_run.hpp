// Running `mesen participant` as a performer would, on the simulated headset through the stock
// OpenXR loader: a scenario written for the test, captures in a folder of its own, the output
// and exit status kept.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace mesen::app::test {

struct ParticipantRun {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

// A fresh folder under the system's temporary one.
std::filesystem::path fresh_dir(const std::string& name);
// Runs the mesen executable with args, the environment given added; waits for it.
ParticipantRun run_mesen(const std::vector<std::string>& args, const std::map<std::string, std::string>& env);
// The simulated runtime, a scenario, captures into capture_dir and the core validation layer on.
std::map<std::string, std::string> simulated_headset(const std::filesystem::path& scenario,
                                                     const std::filesystem::path& capture_dir);

// `mesen studio` running beside the test (on 127.0.0.1, a port the system picks, at most 120 s):
// constructed once its first line has said the port (waited for, 30 s at most), stopped by SIGTERM.
struct Studio {
  explicit Studio(const std::vector<std::string>& extra_args);
  Studio(const Studio&) = delete;
  Studio& operator=(const Studio&) = delete;
  // SIGTERM, then everything it prints until it exits; its exit code.
  int stop();

  int port = 0;  // 0: it did not start (output says why)
  std::string output;

 private:
  bool read_some();
  int pid_ = -1;
  int out_fd_ = -1;
};

}  // namespace mesen::app::test
