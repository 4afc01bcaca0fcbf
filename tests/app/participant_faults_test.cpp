// `mesen participant` through faults, on the simulated headset: the chest tracker and a
// controller lost and back mid-run, the session lost and made again, the runtime ending the
// session by itself; the run survives each and exits 0. Without a runtime: one line saying what
// to do, exit 2. A calibration taken with --calibrate is kept per performer and read next time.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include <fmt/format.h>

#include "mesen/render/png_file.hpp"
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

// The share of pixels in the top half of both eyes that differ by more than a few levels.
double top_half_difference(const render::RgbaImage& a, const render::RgbaImage& b) {
  if (a.width_px != b.width_px || a.height_px != b.height_px || a.width_px == 0) return 1.0;
  size_t differ = 0, count = 0;
  for (uint32_t y = 0; y < a.height_px / 2; ++y)
    for (uint32_t x = 0; x < a.width_px; ++x, ++count) {
      int d = 0;
      for (int c = 0; c < 3; ++c) d += std::abs(int(a.pixel(x, y)[c]) - int(b.pixel(x, y)[c]));
      if (d > 12) ++differ;
    }
  return double(differ) / double(count);
}

TEST(ParticipantFaults, ARecentrePutsTheHeadThereAtTheAvatarsEyes) {
  // The performer slides 20 cm to the left, then recentres (SteamVR's "reset seated position"):
  // from then on the view is the one of a performer who never moved.
  const std::string capture = "[capture]\nevery_frames = 9\n";
  const std::filesystem::path moved = fresh_dir("recentre"), still = fresh_dir("not_recentred");
  write(moved / "scenario.toml", std::string(kSmallHeadset) + capture + R"(
[session]
recenter_at_s = 1.0
[devices.hmd]
motion = "keyframes"
keyframes = [
  { t_s = 0.0, position = [0.0, 1.2, 0.0] },
  { t_s = 0.1, position = [0.0, 1.2, 0.0] },
  { t_s = 0.3, position = [-0.2, 1.2, 0.0] },
]
)");
  write(still / "scenario.toml", std::string(kSmallHeadset) + capture + "[devices.hmd]\nmotion = \"still\"\nposition = [0.0, 1.2, 0.0]\n");
  const ParticipantRun run = run_mesen({"participant", "--solo", "--frames", "46"}, simulated_headset(moved / "scenario.toml", moved));
  const ParticipantRun reference =
      run_mesen({"participant", "--solo", "--frames", "46"}, simulated_headset(still / "scenario.toml", still));
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(reference.exit_code, 0) << reference.output;
  EXPECT_TRUE(std::regex_search(run.output, std::regex("t=1\\.0[0-9] s: recentred"))) << run.output;
  const auto frame = [](const std::filesystem::path& dir, int n) {
    return render::read_png((dir / fmt::format("frame_{:06d}.png", n)).string());
  };
  // Slid and not yet recentred (frame 27, t = 0.9 s): the view is 20 cm off the reference's.
  EXPECT_GT(top_half_difference(frame(moved, 27), frame(still, 27)), 0.03);
  // Recentred (frame 45, t = 1.5 s): the reference's view again.
  EXPECT_LT(top_half_difference(frame(moved, 45), frame(still, 45)), 0.005);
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
