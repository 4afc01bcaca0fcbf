// Timed events (press and value windows, tracker disconnect windows), the trace read into
// motions, the environment's overrides, and every bundled scenario loading.
#include <gtest/gtest.h>
#include <gmock/gmock.h>

#include <filesystem>

#include "pose_trace.hpp"
#include "scenario_test_util.hpp"

namespace mesen::simxr::test {
namespace {

using ::testing::HasSubstr;

const char* const events_scene = R"(
[[events]]
t_s = 2.0
kind = "press"
device = "right_controller"
component = "trigger/click"
duration_s = 0.5

[[events]]
t_s = 3.0
kind = "value"
device = "left_controller"
component = "trackpad/x"
value = -0.5
duration_s = 1.0

[[events]]
t_s = 3.5
kind = "value"
device = "left_controller"
component = "trackpad/x"
value = 0.25
duration_s = 0.2

[[events]]
t_s = 8.5
kind = "reconnect"
device = "chest"

[[events]]
t_s = 8.0
kind = "disconnect"
device = "chest"

[[events]]
t_s = 1.0
kind = "press"
device = "chest"
component = "menu/click"
)";

TEST(ScenarioEvents, PressHoldsOverItsWindow) {
  std::string error;
  const auto s = parse(events_scene, error);
  ASSERT_TRUE(s) << error;
  // [2.0, 2.5): pressed from its start, released at its end.
  EXPECT_EQ(s->input("right_controller", "trigger/click", 1.999), 0.0f);
  EXPECT_EQ(s->input("right_controller", "trigger/click", 2.0), 1.0f);
  EXPECT_EQ(s->input("right_controller", "trigger/click", 2.499), 1.0f);
  EXPECT_EQ(s->input("right_controller", "trigger/click", 2.5), 0.0f);
  // A clicked trigger is a fully pulled one; the other hand and other buttons stay idle.
  EXPECT_EQ(s->input("right_controller", "trigger/value", 2.2), 1.0f);
  EXPECT_EQ(s->input("left_controller", "trigger/click", 2.2), 0.0f);
  EXPECT_EQ(s->input("right_controller", "squeeze/click", 2.2), 0.0f);
  // The default press lasts 0.2 s; trackers have buttons too.
  EXPECT_EQ(s->input("chest", "menu/click", 1.1), 1.0f);
  EXPECT_EQ(s->input("chest", "menu/click", 1.2), 0.0f);
}

TEST(ScenarioEvents, AnalogValueHoldsAndTheLaterWindowWins) {
  std::string error;
  const auto s = parse(events_scene, error);
  ASSERT_TRUE(s) << error;
  EXPECT_EQ(s->input("left_controller", "trackpad/x", 2.9), 0.0f);
  EXPECT_EQ(s->input("left_controller", "trackpad/x", 3.2), -0.5f);
  EXPECT_EQ(s->input("left_controller", "trackpad/x", 3.6), 0.25f);  // [3.5, 3.7) inside [3, 4)
  EXPECT_EQ(s->input("left_controller", "trackpad/x", 3.8), -0.5f);
  EXPECT_EQ(s->input("left_controller", "trackpad/x", 4.0), 0.0f);
}

TEST(ScenarioEvents, TrackerIsDisconnectedBetweenItsEvents) {
  std::string error;
  const auto s = parse(events_scene, error);
  ASSERT_TRUE(s) << error;
  EXPECT_TRUE(s->connected("chest", 7.999));
  EXPECT_FALSE(s->connected("chest", 8.0));
  EXPECT_FALSE(s->connected("chest", 8.499));
  EXPECT_TRUE(s->connected("chest", 8.5));
  EXPECT_TRUE(s->connected("chest", 1000.0));
  EXPECT_TRUE(s->connected("hmd", 8.2));
  EXPECT_TRUE(s->connected("right_controller", 8.2));
}

TEST(ScenarioEvents, DisconnectWithoutReconnectLastsForever) {
  std::string error;
  const auto s = parse("[[events]]\nt_s = 1\nkind = \"disconnect\"\ndevice = \"left_controller\"\n", error);
  ASSERT_TRUE(s) << error;
  EXPECT_TRUE(s->connected("left_controller", 0.5));
  EXPECT_FALSE(s->connected("left_controller", 1e5));
}

TEST(ScenarioTrace, RowsBecomeKeyframesPerDevice) {
  std::string error;
  const std::vector<std::string> known = {"hmd", "chest"};
  // Two devices interleaved; the hmd turns 90° about +Y in 1 s (q = (0, sin 45°, 0, cos 45°)).
  const auto trace = parse_pose_trace(
      "# a comment\nt_s, device, px, py, pz, qx, qy, qz, qw\n"
      "0,hmd,0,1.2,0,0,0,0,1\n0,chest,0,0.9,0,0,0,0,1\n\n1,hmd,1,1.2,0,0,0.70710678,0,0.70710678\r\n",
      "t.csv", known, error);
  ASSERT_TRUE(trace) << error;
  ASSERT_EQ(trace->by_device.at("hmd").size(), 2u);
  ASSERT_EQ(trace->by_device.at("chest").size(), 1u);
  Motion m;
  m.kind = Motion::Kind::keyframes;
  m.keyframes = trace->by_device.at("hmd");
  const DevicePose mid = evaluate(m, 0.5);
  EXPECT_NEAR(mid.stage_from_device.position.x, 0.5f, 1e-6f);
  EXPECT_NEAR(mid.stage_from_device.orientation.y, std::sin(std::numbers::pi / 8), 1e-6);
  EXPECT_NEAR(mid.linear_velocity_mps.x, 1.0f, 1e-6f);
  EXPECT_NEAR(mid.angular_velocity_radps.y, std::numbers::pi / 2, 1e-5);
}

TEST(ScenarioTrace, BadRowsNameTheLine) {
  const std::vector<std::string> known = {"hmd"};
  const std::string header = "t_s,device,px,py,pz,qx,qy,qz,qw\n";
  const auto error_of_trace = [&](const std::string& text) {
    std::string error;
    EXPECT_FALSE(parse_pose_trace(text, "t.csv", known, error)) << text;
    return error;
  };
  EXPECT_EQ(error_of_trace("time,device,x,y,z\n"),
            "t.csv:1: the header must be 't_s,device,px,py,pz,qx,qy,qz,qw', not 'time,device,x,y,z'");
  EXPECT_EQ(error_of_trace(""), "t.csv: empty trace (the first line must be 't_s,device,px,py,pz,qx,qy,qz,qw')");
  EXPECT_EQ(error_of_trace(header + "0,hmd,0,1.2,0,0,0,1\n"),
            "t.csv:2: 8 fields, but a row has 9 (t_s,device,px,py,pz,qx,qy,qz,qw)");
  EXPECT_EQ(error_of_trace(header + "0,hmd,0,1.2m,0,0,0,0,1\n"), "t.csv:2: py '1.2m' is not a finite number");
  EXPECT_EQ(error_of_trace(header + "nan,hmd,0,1.2,0,0,0,0,1\n"), "t.csv:2: t_s 'nan' is not a finite number");
  EXPECT_EQ(error_of_trace(header + "0,hmd,0,1.2,0,0,0,0,2\n"),
            "t.csv:2: orientation (qx, qy, qz, qw) has length 2, not 1 (a unit quaternion is needed)");
  EXPECT_EQ(error_of_trace(header + "1,hmd,0,1.2,0,0,0,0,1\n0.5,hmd,0,1.2,0,0,0,0,1\n"),
            "t.csv:3: t_s 0.5 for 'hmd' is not after its previous row (1): times must increase");
  EXPECT_EQ(error_of_trace(header + "0,eyes,0,1.2,0,0,0,0,1\n"), "t.csv:2: unknown device 'eyes' (this scenario has hmd)");
}

TEST(ScenarioEnvironment, VariablesOverrideTheFile) {
  const std::string path = write_file(test_dir() / "s.toml",
                                      "[session]\nstop_after_frames = 100\n[capture]\nevery_frames = 7\ndir = \"from_file\"\n");
  std::string error;
  Scenario::Environment env;
  env.scenario_path = path.c_str();
  auto s = Scenario::from_environment(env, error);
  ASSERT_TRUE(s) << error;
  EXPECT_EQ(s->stop_after_frames, 100);
  EXPECT_EQ(s->capture_dir, "from_file");
  EXPECT_EQ(s->capture_every_frames, 7);
  env.exit_after_frames = "5";
  env.capture_dir = "/tmp/frames";
  s = Scenario::from_environment(env, error);
  ASSERT_TRUE(s) << error;
  EXPECT_EQ(s->stop_after_frames, 5);
  EXPECT_EQ(s->capture_dir, "/tmp/frames");
  EXPECT_EQ(s->capture_every_frames, 7);
  EXPECT_TRUE(s->capture_enabled());
}

TEST(ScenarioEnvironment, CaptureDirectoryAloneCapturesOneFrameASecond) {
  std::string error;
  Scenario::Environment env;
  env.capture_dir = "frames";
  auto s = Scenario::from_environment(env, error);
  ASSERT_TRUE(s) << error;
  EXPECT_EQ(s->capture_every_frames, 90);  // the default 90 Hz
  const std::string path = write_file(test_dir() / "s.toml", "[display]\nrate_hz = 60\n[capture]\nevery_frames = 3\n");
  env.scenario_path = path.c_str();
  env.capture_dir = nullptr;
  s = Scenario::from_environment(env, error);
  ASSERT_TRUE(s) << error;
  EXPECT_FALSE(s->capture_enabled());  // a count but nowhere to write: off
  EXPECT_EQ(s->capture_every_frames, 0);
  const std::string sixty = write_file(test_dir() / "sixty.toml", "[display]\nrate_hz = 60\n");
  env.scenario_path = sixty.c_str();
  env.capture_dir = "frames";
  s = Scenario::from_environment(env, error);
  ASSERT_TRUE(s) << error;
  EXPECT_EQ(s->capture_every_frames, 60);
}

TEST(ScenarioEnvironment, RateAndCaptureCountFromVariables) {
  std::string error;
  Scenario::Environment env;
  env.display_rate = "30";
  env.capture_dir = "frames";
  auto s = Scenario::from_environment(env, error);
  ASSERT_TRUE(s) << error;
  EXPECT_DOUBLE_EQ(s->display_rate_hz, 30.0);
  EXPECT_EQ(s->capture_every_frames, 30);  // one a second at the new rate
  env.capture_every = "5";
  s = Scenario::from_environment(env, error);
  ASSERT_TRUE(s) << error;
  EXPECT_EQ(s->capture_every_frames, 5);
  env.display_rate = "600";
  EXPECT_FALSE(Scenario::from_environment(env, error));
  EXPECT_EQ(error, "MESEN_SIMXR_DISPLAY_RATE_HZ='600' is not a display rate from 10 to 500 Hz");
  env.display_rate = "30Hz";
  EXPECT_FALSE(Scenario::from_environment(env, error));
  env.display_rate = nullptr;
  env.clock = "real";
  s = Scenario::from_environment(env, error);
  ASSERT_TRUE(s) << error;
  EXPECT_EQ(s->clock, Clock::real_time);
  env.clock = "wall";
  EXPECT_FALSE(Scenario::from_environment(env, error));
  EXPECT_EQ(error, "MESEN_SIMXR_CLOCK='wall' is not a clock: expected virtual or real");
  env.clock = nullptr;
  env.capture_every = "-1";
  EXPECT_FALSE(Scenario::from_environment(env, error));
  EXPECT_EQ(error, "MESEN_SIMXR_CAPTURE_EVERY_FRAMES='-1' is not a positive frame count");
}

TEST(ScenarioEnvironment, BadVariablesAreErrors) {
  std::string error;
  Scenario::Environment env;
  env.exit_after_frames = "five";
  EXPECT_FALSE(Scenario::from_environment(env, error));
  EXPECT_EQ(error, "MESEN_SIMXR_EXIT_AFTER_FRAMES='five' is not a positive frame count");
  env.exit_after_frames = "0";
  EXPECT_FALSE(Scenario::from_environment(env, error));
  env.exit_after_frames = nullptr;
  env.scenario_path = "/nonexistent/s.toml";
  EXPECT_FALSE(Scenario::from_environment(env, error));
  EXPECT_THAT(error, HasSubstr("/nonexistent/s.toml: cannot open"));
  env.scenario_path = "";  // empty = unset
  EXPECT_TRUE(Scenario::from_environment(env, error)) << error;
}

TEST(ScenarioBundled, EveryBundledScenarioLoads) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(MESEN_SIMXR_ASSETS)) {
    if (entry.path().extension() != ".toml") continue;
    std::string error;
    const auto s = Scenario::load(entry.path().string(), error);
    EXPECT_TRUE(s) << error;
    ++count;
  }
  EXPECT_GE(count, 2);
}

TEST(ScenarioBundled, SeatsAAndBAreTwoPeople) {
  std::string error;
  const auto a = Scenario::load(std::string(MESEN_SIMXR_ASSETS) + "/seat_a.toml", error);
  ASSERT_TRUE(a) << error;
  const auto b = Scenario::load(std::string(MESEN_SIMXR_ASSETS) + "/seat_b.toml", error);
  ASSERT_TRUE(b) << error;
  EXPECT_EQ(a->seat, "a");
  EXPECT_EQ(b->seat, "b");
  EXPECT_NE(a->trackers.at(0).serial, b->trackers.at(0).serial);
  // Seat b's head follows its trace: 25° to the left at 2 s (Ry(25°)·Rx(−3°) in the CSV).
  const Quat q = orientation(b->pose("hmd", 2.0));
  const Vec3 forward = rotate(q, {0, 0, -1});
  EXPECT_NEAR(std::atan2(-forward.x, -forward.z), 25 * std::numbers::pi / 180, 1e-3);
  // Seat a's right hand waves between 3 s and 6 s, and rests before.
  EXPECT_GT(a->pose("right_controller", 4.2).stage_from_device.position.y, 1.2f);
  EXPECT_NEAR(a->pose("right_controller", 1.0).stage_from_device.position.y, 0.8f, 1e-6f);
}

TEST(ScenarioBundled, SeatCIsAThirdPerson) {
  std::string error;
  const auto c = Scenario::load(std::string(MESEN_SIMXR_ASSETS) + "/seat_c.toml", error);
  ASSERT_TRUE(c) << error;
  EXPECT_EQ(c->seat, "c");
  EXPECT_EQ(c->trackers.at(0).serial, "MESEN-TRK-CHEST-C");
  // Seated: the head at about 1.2 m above its stage, the hands at the lap.
  EXPECT_NEAR(c->pose("hmd", 1.0).stage_from_device.position.y, 1.18f, 0.02f);
  EXPECT_LT(c->pose("right_controller", 1.0).stage_from_device.position.y, 0.9f);
}

}  // namespace
}  // namespace mesen::simxr::test
