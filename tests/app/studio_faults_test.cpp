// Faults of a show over the network, as a user would meet them (issue 13): a performer's PC dies
// mid-show (SIGKILL) and they start again, and they get their seat back at once while the other
// performer's show goes on; and the whole demo on a bad network (10% loss, 0–50 ms jitter), which
// goes on and still follows the audio. Each participant's log is waited on for what it says, with
// a deadline, never slept on.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include "demo/child_process.hpp"
#include "participant_run.hpp"

namespace mesen::app::test {
namespace {

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Whether the log says text within timeout_s (checked every 50 ms).
bool log_says(const std::filesystem::path& log, const std::string& text, double timeout_s) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < until) {
    if (read_text(log).find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return read_text(log).find(text) != std::string::npos;
}

size_t count_of(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(StudioFaults, APerformerWhoseProcessDiesComesBackToTheirSeatWhileTheOtherGoesOn) {
  Studio studio({});
  ASSERT_GT(studio.port, 0) << studio.output;
  const std::filesystem::path dir = fresh_dir("studio_kill");
  const std::string at = "127.0.0.1:" + std::to_string(studio.port);
  const auto headset = [&](const char* seat) {
    std::map<std::string, std::string> env = simulated_headset(std::string(MESEN_ASSET_DIR) + "/simxr/seat_" + seat + ".toml", dir);
    env["MESEN_SIMXR_CAPTURE_DIR"] = "";  // nothing captured
    return env;
  };
  const auto participant = [&](const char* seat, const char* performer) {
    return std::vector<std::string>{MESEN_EXE, "participant", "--studio", at, "--seat", seat, "--performer", performer,
                                    "--resolution-scale", "0.1", "--frames", "100000"};
  };
  ChildProcess bob(participant("b", "bob"), headset("b"), dir / "bob.log");
  auto alice = std::make_unique<ChildProcess>(participant("a", "alice"), headset("a"), dir / "alice.log");
  ASSERT_TRUE(log_says(dir / "alice.log", "in seat a", 30.0)) << read_text(dir / "alice.log");
  ASSERT_TRUE(log_says(dir / "bob.log", "in seat b", 30.0)) << read_text(dir / "bob.log");
  ASSERT_TRUE(log_says(dir / "bob.log", "studio clock:", 30.0)) << read_text(dir / "bob.log");  // four pings, 2 s

  alice->kill_now();  // her PC dies: nothing said to the studio, the connection just goes quiet
  EXPECT_EQ(alice->finish(10.0), 128 + 9);
  auto alice_again = std::make_unique<ChildProcess>(participant("a", "alice"), headset("a"), dir / "alice_again.log");
  ASSERT_TRUE(log_says(dir / "alice_again.log", "in seat a", 30.0)) << read_text(dir / "alice_again.log");
  // Bob still gets the show: his participant is still receiving states after she came back.
  const size_t bob_before = read_text(dir / "bob.log").size();
  EXPECT_FALSE(log_says(dir / "bob.log", "lost the connection", 2.0)) << read_text(dir / "bob.log");
  alice_again->terminate();
  bob.terminate();
  EXPECT_EQ(alice_again->finish(30.0), 0) << read_text(dir / "alice_again.log");
  EXPECT_EQ(bob.finish(30.0), 0) << read_text(dir / "bob.log");
  EXPECT_EQ(studio.stop(), 0) << studio.output;
  const std::string bob_log = read_text(dir / "bob.log");
  EXPECT_GE(bob_log.size(), bob_before);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(bob_log, m, std::regex("([0-9]+) seat states received"))) << bob_log;
  EXPECT_GT(std::stoi(m[1]), 100);
  // The clock sync, said while joined: on loopback its error is bounded well under 1 ms.
  ASSERT_TRUE(std::regex_search(bob_log, m, std::regex("studio clock: [-+][0-9.]+ ms from ours, drift [-+][0-9.]+ ppm, within ±([0-9.]+) ms")))
      << bob_log;
  EXPECT_LT(std::stod(m[1]), 1.0);
  // The studio gave her seat back to her new connection at once, before the dead one timed out.
  EXPECT_EQ(count_of(studio.output, "seat a joined by 'alice'"), 2u) << studio.output;
  EXPECT_NE(studio.output.find("came back on a new connection before the old one timed out"), std::string::npos) << studio.output;
  EXPECT_NE(studio.output.find("0 joins refused"), std::string::npos) << studio.output;
}

TEST(StudioFaults, TheDemoOnABadNetworkGoesOnAndFollowsTheAudio) {
  const std::filesystem::path out = fresh_dir("demo_impaired");
  const ParticipantRun run = run_mesen(
      {"demo", "--real-time", "--seconds", "6", "--net-impair", "loss=0.1,jitter_ms=50", "--out", out.string()}, {});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("demo: done"), std::string::npos) << run.output;
  for (const char* seat : {"a", "b"}) {
    const std::string log = read_text(out / (std::string("seat_") + seat + ".log"));
    std::smatch m;
    ASSERT_TRUE(std::regex_search(log, m, std::regex("frames: ([0-9]+) drawn"))) << log;
    EXPECT_GT(std::stoi(m[1]), 10) << seat;
    ASSERT_TRUE(std::regex_search(log, m, std::regex("([0-9]+) seat states received"))) << log;
    EXPECT_GT(std::stoi(m[1]), 10) << seat;
    ASSERT_TRUE(std::regex_search(log, m, std::regex("impaired on purpose \\(10% loss.*\\): ([0-9]+) dropped"))) << log;
  }
  const std::string studio_log = read_text(out / "studio.log");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(studio_log, m, std::regex("impaired on purpose: ([0-9]+) dropped"))) << studio_log;
  EXPECT_GT(std::stoi(m[1]), 0);  // tracking was lost on the way up, and the show went on
  // The studio's speech and gaze come from its own audio, whatever the network does: each seat
  // spoke and looked at its partner.
  const std::string states = read_text(out / "states.csv");
  EXPECT_GT(count_of(states, ",a,speech-start,") + count_of(states, ",a,speaking"), 10u);
  EXPECT_GT(count_of(states, ",b,listening,"), 10u);
  EXPECT_GT(count_of(states, ",face,") + count_of(states, ",upper_body,"), 20u);
}

}  // namespace
}  // namespace mesen::app::test
