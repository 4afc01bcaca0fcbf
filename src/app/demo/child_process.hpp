// A program the demo runs beside itself (the studio, each participant): its output to a log
// file, its environment the demo's with some variables added, and its end polled, never waited
// for without a limit. A child still running when its ChildProcess goes is stopped (SIGTERM, then
// SIGKILL after 5 s).
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <sys/types.h>
#include <vector>

namespace mesen::app {

class ChildProcess {
 public:
  // Throws std::runtime_error naming the program when it cannot be started or the log not opened.
  ChildProcess(const std::vector<std::string>& args, const std::map<std::string, std::string>& extra_env,
               const std::filesystem::path& log);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // The exit code once it has ended (128 + n for a signal n), else none.
  std::optional<int> poll();
  void terminate();  // SIGTERM (it finishes what it writes and says what it did)
  void kill_now();   // SIGKILL: a crash, as far as anyone else can tell
  // Waits up to timeout_s for the end, then SIGKILLs it; the exit code.
  int finish(double timeout_s);
  const std::filesystem::path& log() const { return log_; }

 private:
  pid_t pid_ = -1;
  std::optional<int> exit_code_;
  std::filesystem::path log_;
};

// This program's own executable (/proc/self/exe), to run its other commands.
std::filesystem::path own_executable();

}  // namespace mesen::app
