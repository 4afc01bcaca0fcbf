#include "participant_run.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <regex>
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

Studio::Studio(const std::vector<std::string>& extra) {
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
  pid_ = fork();
  if (pid_ < 0) throw std::runtime_error("fork failed");
  if (pid_ == 0) {
    dup2(fds[1], STDOUT_FILENO);
    dup2(fds[1], STDERR_FILENO);
    close(fds[0]);
    close(fds[1]);
    std::vector<std::string> args = {MESEN_EXE, "studio", "--listen", "127.0.0.1:0", "--seconds", "120"};
    args.insert(args.end(), extra.begin(), extra.end());
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  close(fds[1]);
  out_fd_ = fds[0];
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  const std::regex listening("on 127\\.0\\.0\\.1:([0-9]+)");
  std::smatch m;
  while (std::chrono::steady_clock::now() < deadline && !std::regex_search(output, m, listening)) {
    pollfd p{out_fd_, POLLIN, 0};
    if (::poll(&p, 1, 100) > 0 && !read_some()) break;
  }
  if (std::regex_search(output, m, listening)) port = std::stoi(m[1]);
}

bool Studio::read_some() {
  char buffer[4096];
  const ssize_t n = read(out_fd_, buffer, sizeof buffer);
  if (n <= 0) return false;
  output.append(buffer, size_t(n));
  return true;
}

int Studio::stop() {
  kill(pid_, SIGTERM);
  while (read_some()) {
  }
  int status = 0;
  waitpid(pid_, &status, 0);
  close(out_fd_);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace mesen::app::test
