// A show over the network on one machine: `mesen studio` on a port the system picks, and
// `mesen participant --studio` on the simulated headset (real clock) joining it. The participant
// joins seat a and draws the other seat from the studio's states; the studio sees it join, takes
// its tracking and ends cleanly on SIGTERM. With a secret, the right one joins and a wrong one is
// refused. The studio's first line is waited for (its port), never slept on.
#include <gtest/gtest.h>

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <regex>

#include "participant_run.hpp"

namespace mesen::app::test {
namespace {

struct Studio {
  pid_t pid = -1;
  int out_fd = -1;
  std::string output;
  int port = 0;

  explicit Studio(const std::vector<std::string>& extra) {
    int fds[2];
    if (pipe(fds) != 0) throw std::runtime_error("pipe");
    pid = fork();
    if (pid == 0) {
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
    out_fd = fds[0];
    // Its first line says the port; 30 s at most (a loaded CI machine loads the show slowly).
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    const std::regex listening("on 127\\.0\\.0\\.1:([0-9]+)");
    std::smatch m;
    while (std::chrono::steady_clock::now() < deadline && !std::regex_search(output, m, listening)) {
      pollfd p{out_fd, POLLIN, 0};
      if (::poll(&p, 1, 100) > 0 && !read_some()) break;
    }
    if (std::regex_search(output, m, listening)) port = std::stoi(m[1]);
  }
  bool read_some() {
    char buffer[4096];
    const ssize_t n = read(out_fd, buffer, sizeof buffer);
    if (n <= 0) return false;
    output.append(buffer, size_t(n));
    return true;
  }
  // SIGTERM, then everything it prints until it exits; its exit code.
  int stop() {
    kill(pid, SIGTERM);
    while (read_some()) {
    }
    int status = 0;
    waitpid(pid, &status, 0);
    close(out_fd);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
};

// A small real-clock headset (frames as fast as lavapipe draws them), 60 frames.
std::map<std::string, std::string> headset(const std::string& name) {
  const std::filesystem::path dir = fresh_dir(name);
  std::ofstream(dir / "scenario.toml") << "seat = \"a\"\nclock = \"real\"\n[display]\nrate_hz = 30\neye_width_px = 64\n"
                                          "eye_height_px = 72\n[session]\nstop_after_frames = 60\n";
  return simulated_headset(dir / "scenario.toml", dir);
}

TEST(StudioShow, AParticipantJoinsTheStudioAndTheirTrackingArrives) {
  Studio studio({});
  ASSERT_GT(studio.port, 0) << studio.output;
  const ParticipantRun run = run_mesen(
      {"participant", "--studio", "127.0.0.1:" + std::to_string(studio.port), "--performer", "alice"}, headset("studio_join"));
  const int studio_exit = studio.stop();
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("studio: joined show 'mesen' at 127.0.0.1:" + std::to_string(studio.port) + " in seat a"),
            std::string::npos)
      << run.output;
  EXPECT_EQ(studio_exit, 0) << studio.output;
  EXPECT_NE(studio.output.find("seat a joined by 'alice'"), std::string::npos) << studio.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(studio.output, m, std::regex("([0-9]+) seat states sent, ([0-9]+) tracking messages received, "
                                                             "0 packets rejected, 0 joins refused")))
      << studio.output;
  EXPECT_GT(std::stoi(m[1]), 0);
  EXPECT_GT(std::stoi(m[2]), 10);  // about one a frame once joined
}

TEST(StudioShow, OnlyTheRightSecretJoins) {
  const std::filesystem::path dir = fresh_dir("studio_secret");
  std::ofstream(dir / "right.secret") << "a long passphrase for the test show\n";
  std::ofstream(dir / "wrong.secret") << "another long passphrase, not it\n";
  Studio studio({"--secret-file", (dir / "right.secret").string()});
  ASSERT_GT(studio.port, 0) << studio.output;
  const std::string at = "127.0.0.1:" + std::to_string(studio.port);
  const ParticipantRun wrong = run_mesen({"participant", "--studio", at, "--performer", "mallory", "--secret-file",
                                          (dir / "wrong.secret").string()},
                                         headset("studio_wrong"));
  const ParticipantRun right = run_mesen({"participant", "--studio", at, "--performer", "alice", "--secret-file",
                                          (dir / "right.secret").string()},
                                         headset("studio_right"));
  studio.stop();
  EXPECT_NE(wrong.output.find("studio: refused (wrong secret)"), std::string::npos) << wrong.output;
  EXPECT_EQ(wrong.output.find("studio: joined"), std::string::npos) << wrong.output;
  EXPECT_NE(right.output.find("studio: joined show 'mesen'"), std::string::npos) << right.output;
  EXPECT_NE(studio.output.find("1 joins refused"), std::string::npos) << studio.output;
}

}  // namespace
}  // namespace mesen::app::test
