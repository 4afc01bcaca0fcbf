#include "participant_run.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <stdexcept>

namespace mesen::app::test {

std::filesystem::path fresh_dir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("mesen_test_" + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

ParticipantRun run_mesen(const std::vector<std::string>& args, const std::map<std::string, std::string>& env) {
  int pipe_fds[2];
  if (pipe(pipe_fds) != 0) throw std::runtime_error("pipe failed");
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    dup2(pipe_fds[1], STDOUT_FILENO);
    dup2(pipe_fds[1], STDERR_FILENO);
    close(pipe_fds[0]);
    close(pipe_fds[1]);
    for (const auto& [key, value] : env) setenv(key.c_str(), value.c_str(), 1);
    std::vector<char*> argv;
    std::string exe = MESEN_EXE;
    argv.push_back(exe.data());
    std::vector<std::string> copies = args;
    for (std::string& a : copies) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  close(pipe_fds[1]);
  ParticipantRun run;
  std::array<char, 4096> buffer;
  for (ssize_t n; (n = read(pipe_fds[0], buffer.data(), buffer.size())) > 0;) run.output.append(buffer.data(), size_t(n));
  close(pipe_fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return run;
}

std::map<std::string, std::string> simulated_headset(const std::filesystem::path& scenario,
                                                     const std::filesystem::path& capture_dir) {
  return {{"XR_RUNTIME_JSON", MESEN_SIMXR_MANIFEST},
          {"MESEN_SIMXR_SCENARIO", scenario.string()},
          {"MESEN_SIMXR_CAPTURE_DIR", capture_dir.string()},
          {"XR_ENABLE_API_LAYERS", "XR_APILAYER_LUNARG_core_validation"},
          // Calibrations of these runs go here, not into the user's config.
          {"XDG_CONFIG_HOME", (capture_dir / "config").string()}};
}

}  // namespace mesen::app::test
