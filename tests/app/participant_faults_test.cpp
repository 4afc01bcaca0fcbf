// `mesen participant` through faults, on the simulated headset: the chest tracker and a
// controller lost and back mid-run, the session lost and made again, the runtime ending the
// session by itself; the run survives each and exits 0. Without a runtime: one line saying what
// to do, exit 2. A calibration taken with --calibrate is kept per performer and read next time.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "participant_run.hpp"

namespace mesen::app::test {
namespace {

void write(const std::filesystem::path& file, const std::string& text) { std::ofstream(file) << text; }

constexpr const char* kSmallHeadset = R"(seat = "a"
[display]
rate_hz = 30
eye_width_px = 64
eye_height_px = 72
)";

size_t find_in_order(const std::string& text, const std::vector<std::string>& lines) {
  size_t at = 0;
  for (const std::string& line : lines) {
    at = text.find(line, at);
    if (at == std::string::npos) return std::string::npos;
  }
  return at;
}

TEST(ParticipantFaults, SurvivesLostDevicesAndALostSession) {
  const std::filesystem::path dir = fresh_dir("faults");
  write(dir / "scenario.toml", std::string(kSmallHeadset) + R"(
[session]
lose_at_s = 2.0
[[events]]
t_s = 0.5
kind = "disconnect"
device = "chest"
[[events]]
t_s = 1.0
kind = "reconnect"
device = "chest"
[[events]]
t_s = 1.2
kind = "disconnect"
device = "right_controller"
[[events]]
t_s = 1.6
kind = "reconnect"
device = "right_controller"
)");
  const ParticipantRun run = run_mesen({"participant", "--solo", "--frames", "120"}, simulated_headset(dir / "scenario.toml", dir));
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(find_in_order(run.output, {"seat a tracked: 4/4", "seat a tracked: 3/4 (chest lost)", "seat a tracked: 4/4",
                                       "seat a tracked: 3/4 (right hand lost)", "seat a tracked: 4/4", "session 1 lost: making a new one",
                                       "session 2: FOCUSED", "session 2: EXITING"}),
            std::string::npos)
      << run.output;
  // Frames of both sessions are counted; the second session starts drawing again.
  EXPECT_TRUE(std::regex_search(run.output, std::regex("frames: 1[01][0-9] drawn of 120, 0 missed at 30 Hz"))) << run.output;
}

TEST(ParticipantFaults, ARuntimeDrivenStopEndsTheRunCleanly) {
  const std::filesystem::path dir = fresh_dir("stopping");
  write(dir / "scenario.toml", std::string(kSmallHeadset) + "[session]\nstop_after_frames = 45\n");
  const ParticipantRun run = run_mesen({"participant", "--solo"}, simulated_headset(dir / "scenario.toml", dir));
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(find_in_order(run.output, {"session 1: FOCUSED", "session 1: STOPPING", "session 1: EXITING", "frames: 44 drawn of 45"}),
            std::string::npos)
      << run.output;
}

TEST(ParticipantFaults, NoRuntimeSaysWhatToDoAndExits2) {
  const std::filesystem::path dir = fresh_dir("no_runtime");
  const ParticipantRun run =
      run_mesen({"participant", "--solo"}, {{"XR_RUNTIME_JSON", (dir / "missing_runtime.json").string()}});
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("no OpenXR runtime"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("mesen sim-runtime --print-manifest"), std::string::npos) << run.output;
}

TEST(ParticipantFaults, ACalibrationIsKeptPerPerformerAndReadNextTime) {
  const std::filesystem::path dir = fresh_dir("calibration");
  // Arms out to the sides, 1.5 m apart.
  write(dir / "scenario.toml", std::string(kSmallHeadset) + R"(
[devices.left_controller]
motion = "still"
position = [-0.75, 1.1, 0.0]
[devices.right_controller]
motion = "still"
position = [0.75, 1.1, 0.0]
)");
  const auto env = simulated_headset(dir / "scenario.toml", dir);
  const ParticipantRun first =
      run_mesen({"participant", "--solo", "--frames", "30", "--performer", "alice", "--calibrate", "0.5"}, env);
  EXPECT_EQ(first.exit_code, 0) << first.output;
  EXPECT_NE(first.output.find("calibrating in 1 s"), std::string::npos) << first.output;
  EXPECT_NE(first.output.find("calibrated: eyes 0.00 m up, arm span 1.50 m"), std::string::npos) << first.output;
  const std::filesystem::path file = dir / "config" / "mesen" / "performers" / "alice.toml";
  EXPECT_TRUE(std::filesystem::exists(file)) << first.output;
  const ParticipantRun second = run_mesen({"participant", "--solo", "--frames", "5", "--performer", "alice"}, env);
  EXPECT_EQ(second.exit_code, 0) << second.output;
  EXPECT_NE(second.output.find("body from the calibration in " + file.string()), std::string::npos) << second.output;
  // A damaged one is refused by name before the headset starts.
  write(file, "eyes_stage_m = \"up\"\n");
  const ParticipantRun damaged = run_mesen({"participant", "--solo", "--frames", "5", "--performer", "alice"}, env);
  EXPECT_EQ(damaged.exit_code, 2) << damaged.output;
  EXPECT_NE(damaged.output.find("alice.toml"), std::string::npos) << damaged.output;
}

}  // namespace
}  // namespace mesen::app::test
