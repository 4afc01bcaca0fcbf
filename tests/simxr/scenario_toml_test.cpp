// The scenario file: every key read into the Scenario, and every kind of bad input an error that
// names the file, the line and the problem (line numbers counted by hand in the texts below).
#include <gtest/gtest.h>
#include <gmock/gmock.h>

#include <cmath>

#include "scenario_test_util.hpp"

namespace mesen::simxr::test {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

std::string scene_path() { return (test_dir() / "scene.toml").string(); }

TEST(ScenarioToml, EmptyFileIsTheDefaults) {
  std::string error;
  const auto s = parse("", error);
  ASSERT_TRUE(s) << error;
  EXPECT_EQ(s->seat, "a");
  EXPECT_EQ(s->display_rate_hz, 90.0);
  EXPECT_EQ(s->eye_width_px, 1512u);
  EXPECT_EQ(s->eye_height_px, 1680u);
  EXPECT_EQ(s->clock, Clock::virtual_frames);
  EXPECT_EQ(s->stop_after_frames, -1);
  EXPECT_FALSE(s->session_loss_at_s());
  ASSERT_EQ(s->trackers.size(), 1u);
  EXPECT_EQ(s->trackers[0].role, "chest");
  EXPECT_NEAR(s->pose("hmd", 3.0).stage_from_device.position.y, 1.2f, 1e-6f);
  EXPECT_EQ(s->source, scene_path());
}

TEST(ScenarioToml, ReadsEveryTopLevelSection) {
  std::string error;
  const auto s = parse(R"(
description = "test"
seat = "b"
clock = "real"
seed = 7
eye_gaze = true
[display]
rate_hz = 120
eye_width_px = 800
eye_height_px = 900
[session]
stop_after_frames = 42
lose_at_s = 1.5
visibility_mask_change_at_s = 2.5
recenter_at_s = 3.5
[capture]
every_frames = 10
dir = "out"
)",
                       error);
  ASSERT_TRUE(s) << error;
  EXPECT_EQ(s->seat, "b");
  EXPECT_EQ(s->clock, Clock::real_time);
  EXPECT_EQ(s->seed, 7u);
  EXPECT_TRUE(s->eye_gaze);
  EXPECT_EQ(s->display_rate_hz, 120.0);
  EXPECT_EQ(s->display_period_ns(), 8'333'333);  // 1e9 / 120, rounded
  EXPECT_EQ(s->eye_width_px, 800u);
  EXPECT_EQ(s->eye_height_px, 900u);
  EXPECT_EQ(s->stop_after_frames, 42);
  EXPECT_EQ(s->session_loss_at_s(), 1.5);
  EXPECT_EQ(s->visibility_mask_change_at_s, 2.5);
  EXPECT_EQ(s->recenter_at_s, 3.5);
  EXPECT_EQ(s->capture_every_frames, 10);
  EXPECT_EQ(s->capture_dir, "out");
}

TEST(ScenarioToml, StillDeviceAtItsPositionAndAngles) {
  std::string error;
  const auto s = parse(R"(
[devices.left_controller]
motion = "still"
position = [-0.5, 1, 2]
yaw_deg = 90
)",
                       error);
  ASSERT_TRUE(s) << error;
  const DevicePose p = s->pose("left_controller", 10.0);
  EXPECT_NEAR(p.stage_from_device.position.x, -0.5f, 1e-6f);
  EXPECT_NEAR(p.stage_from_device.position.y, 1.0f, 1e-6f);
  EXPECT_NEAR(p.stage_from_device.position.z, 2.0f, 1e-6f);
  // 90° about +Y: (0, sin 45°, 0, cos 45°).
  EXPECT_NEAR(p.stage_from_device.orientation.y, std::sqrt(0.5f), 1e-6f);
  EXPECT_NEAR(p.stage_from_device.orientation.w, std::sqrt(0.5f), 1e-6f);
  // Not named: still at its default.
  EXPECT_NEAR(s->pose("right_controller", 0.0).stage_from_device.position.x, 0.2f, 1e-6f);
}

// [devices.eyes] turns the gaze within the head: with the head yawed 90° left and the eyes 10°
// further, the gaze looks 100° left, from a point the head carries.
TEST(ScenarioToml, EyesTurnTheGazeWithinTheHead) {
  std::string error;
  const auto s = parse(R"(
eye_gaze = true
[devices.hmd]
motion = "still"
position = [0, 1.5, 0]
yaw_deg = 90
[devices.eyes]
motion = "keyframes"
keyframes = [
  { t_s = 0.0, position = [0, 0, -0.05], yaw_deg = 0 },
  { t_s = 1.0, position = [0, 0, -0.05], yaw_deg = 10 },
]
)",
                       error);
  ASSERT_TRUE(s) << error;
  const DevicePose start = s->eye_gaze_pose(0.0);
  // 5 cm ahead of a head facing −X (yawed left from −Z): at x = −0.05.
  EXPECT_NEAR(start.stage_from_device.position.x, -0.05f, 1e-5f);
  EXPECT_NEAR(start.stage_from_device.position.y, 1.5f, 1e-5f);
  EXPECT_NEAR(start.stage_from_device.position.z, 0.0f, 1e-5f);
  const DevicePose end = s->eye_gaze_pose(1.0);
  const XrQuaternionf q = end.stage_from_device.orientation;
  EXPECT_NEAR(2.0 * std::atan2(q.y, q.w) * 180.0 / M_PI, 100.0, 1e-3);
  // Between the keyframes the eyes turn at 10°/s about +Y.
  EXPECT_NEAR(s->eye_gaze_pose(0.5).angular_velocity_radps.y, 10.0 * M_PI / 180.0, 1e-4);
  // Without [devices.eyes] the gaze is the head's.
  const auto plain = parse("", error);
  ASSERT_TRUE(plain) << error;
  EXPECT_NEAR(plain->eye_gaze_pose(2.0).stage_from_device.position.y,
              plain->pose("hmd", 2.0).stage_from_device.position.y, 1e-6f);
}

TEST(ScenarioToml, TrackersReplaceTheDefaultChest) {
  std::string error;
  const auto s = parse(R"(
[[trackers]]
role = "waist"
[[trackers]]
role = "left_foot"
serial = "LHR-1234"
position = [0.1, 0.05, -0.2]
)",
                       error);
  ASSERT_TRUE(s) << error;
  ASSERT_EQ(s->trackers.size(), 2u);
  EXPECT_EQ(s->trackers[0].role, "waist");
  EXPECT_EQ(s->trackers[0].serial, "MESEN-TRK-WAIST");
  EXPECT_EQ(s->trackers[1].serial, "LHR-1234");
  EXPECT_NEAR(s->pose("left_foot", 0.0).stage_from_device.position.z, -0.2f, 1e-6f);
  std::string none_error;
  const auto none = parse("trackers = []\n", none_error);
  ASSERT_TRUE(none) << none_error;
  EXPECT_TRUE(none->trackers.empty());
}

TEST(ScenarioToml, MissingFileNamesIt) {
  std::string error;
  EXPECT_FALSE(Scenario::load("/nonexistent/seat.toml", error));
  EXPECT_THAT(error, StartsWith("/nonexistent/seat.toml: cannot open"));
}

TEST(ScenarioToml, SyntaxErrorHasFileAndLine) {
  EXPECT_THAT(error_of("seat = \"a\"\n[display\nrate_hz = 90\n"),
              AllOf(StartsWith(scene_path() + ":2:"), HasSubstr("not valid TOML")));
}

TEST(ScenarioToml, UnknownKeysAreTyposNotIgnored) {
  EXPECT_EQ(error_of("seat = \"a\"\n[display]\nrate_hx = 90\n"),
            scene_path() + ":3:1: unknown key 'rate_hx' in [display] (known keys: rate_hz, eye_width_px, eye_height_px)");
  EXPECT_THAT(error_of("[session]\nvisibility_mask_change_at_s = -1\n"), HasSubstr("visibility_mask_change_at_s"));
  EXPECT_THAT(error_of("colour = 1\n"), AllOf(StartsWith(scene_path() + ":1:1: unknown key 'colour' in the scenario")));
  EXPECT_THAT(error_of("[devices.head]\nmotion = \"idle\"\n"),
              AllOf(StartsWith(scene_path() + ":1:"), HasSubstr("unknown key 'head' in [devices]")));
  EXPECT_THAT(error_of("[devices.hmd]\nmotion = \"idle\"\nsway = 3\n"),
              AllOf(StartsWith(scene_path() + ":3:1: unknown key 'sway' in devices.hmd"), HasSubstr("sway_mm")));
}

TEST(ScenarioToml, KeyOfAnotherMotionSaysWhichMotionItBelongsTo) {
  EXPECT_EQ(error_of("[devices.hmd]\nmotion = \"still\"\nturn_deg = 3\n"),
            scene_path() +
                ":3:1: devices.hmd.turn_deg belongs to motion = \"idle\", but devices.hmd has motion = \"still\"");
}

TEST(ScenarioToml, WrongTypesSayWhatWasExpected) {
  EXPECT_EQ(error_of("[display]\nrate_hz = \"fast\"\n"),
            scene_path() + ":2:11: display.rate_hz must be a number, not a string");
  EXPECT_EQ(error_of("[display]\neye_width_px = 1512.5\n"),
            scene_path() + ":2:16: display.eye_width_px must be a whole number, not a floating-point");
  EXPECT_EQ(error_of("eye_gaze = 1\n"), scene_path() + ":1:12: scenario.eye_gaze must be true or false, not an integer");
  EXPECT_EQ(error_of("display = 3\n"), scene_path() + ":1:11: display must be a table, not an integer");
  EXPECT_THAT(error_of("[devices.hmd]\nposition = [0, 1]\n"),
              HasSubstr(":2:12: devices.hmd.position must be [x, y, z] in metres"));
}

TEST(ScenarioToml, OutOfRangeValuesGiveTheRange) {
  EXPECT_EQ(error_of("[display]\nrate_hz = 1000\n"),
            scene_path() + ":2:11: display.rate_hz = 1000 is out of range (10 to 500)");
  EXPECT_EQ(error_of("[display]\neye_height_px = 5000\n"),
            scene_path() + ":2:17: display.eye_height_px = 5000 is out of range (16 to 4096)");
  EXPECT_THAT(error_of("[session]\nstop_after_frames = 0\n"), HasSubstr(":2:21: session.stop_after_frames = 0"));
  EXPECT_THAT(error_of("[devices.hmd]\npitch_deg = 120\n"), HasSubstr(":2:13: devices.hmd.pitch_deg = 120"));
}

TEST(ScenarioToml, BadChoicesListTheChoices) {
  EXPECT_EQ(error_of("clock = \"wall\"\n"),
            scene_path() + ":1:9: scenario.clock = \"wall\" is not one of virtual, real");
  EXPECT_EQ(error_of("[devices.hmd]\nmotion = \"dance\"\n"),
            scene_path() + ":2:10: devices.hmd.motion = \"dance\" is not one of still, idle, keyframes, trace");
  EXPECT_THAT(error_of("[[trackers]]\nrole = \"belly\"\n"),
              AllOf(HasSubstr(":2:8: trackers[0].role = \"belly\" is not one of"), HasSubstr("chest")));
  EXPECT_THAT(error_of("seat = \"Seat A\"\n"), HasSubstr(":1:8: seat = \"Seat A\" must be a short name"));
}

TEST(ScenarioToml, TrackersMustBeDistinct) {
  EXPECT_EQ(error_of("[[trackers]]\nrole = \"chest\"\n[[trackers]]\nrole = \"chest\"\n"),
            scene_path() + ":3:1: trackers[1]: a second tracker with role 'chest'");
  EXPECT_THAT(error_of("[[trackers]]\nrole = \"chest\"\nserial = \"X\"\n[[trackers]]\nrole = \"waist\"\nserial = \"X\"\n"),
              HasSubstr(":4:1: trackers[1]: serial 'X' is already the chest tracker's"));
  EXPECT_THAT(error_of("[[trackers]]\nrole = \"chest\"\nserial = \"a/b\"\n"), HasSubstr(":3:10: trackers[0].serial"));
  EXPECT_THAT(error_of("[[trackers]]\nserial = \"X\"\n"), HasSubstr(":1:1: trackers[0] needs role"));
}

TEST(ScenarioToml, KeyframesMustIncreaseInTime) {
  EXPECT_EQ(error_of(R"([devices.hmd]
motion = "keyframes"
keyframes = [
  { t_s = 0.0, position = [0, 1.2, 0] },
  { t_s = 1.0, position = [0, 1.2, 0] },
  { t_s = 1.0, position = [0, 1.3, 0] },
]
)"),
            scene_path() + ":6:11: devices.hmd.keyframes[2].t_s = 1 is not after the keyframe before it (1): times must increase");
  EXPECT_THAT(error_of("[devices.hmd]\nmotion = \"keyframes\"\nkeyframes = []\n"),
              HasSubstr(":3:13: devices.hmd.keyframes must be a non-empty array"));
  EXPECT_THAT(error_of("[devices.hmd]\nmotion = \"keyframes\"\n"), HasSubstr(":1:1: devices.hmd needs keyframes"));
  EXPECT_THAT(error_of("[devices.hmd]\nmotion = \"keyframes\"\nkeyframes = [{ t_s = 0 }]\n"),
              HasSubstr(":3:14: devices.hmd.keyframes[0] needs position"));
  EXPECT_THAT(error_of("[devices.hmd]\nmotion = \"keyframes\"\nkeyframes = [{ t_s = 0, position = [0,0,0], yaw = 1 }]\n"),
              HasSubstr("unknown key 'yaw' in devices.hmd.keyframes[0]"));
}

TEST(ScenarioToml, TraceErrorsNameTheCsvFileAndRow) {
  const std::string csv = (test_dir() / "head.csv").string();
  const std::string scene = "[devices.hmd]\nmotion = \"trace\"\ntrace = \"head.csv\"\n";
  EXPECT_THAT(error_of(scene), AllOf(StartsWith(scene_path() + ":3:9: devices.hmd.trace: " + csv + ": cannot open")));
  write_file(csv, "t_s,device,px,py,pz,qx,qy,qz,qw\n0,hmd,0,1.2,0,0,0,0,1\n1,hmd,0,1.2,0,0,0,0.5,0.5\n");
  EXPECT_THAT(error_of(scene), HasSubstr(csv + ":3: orientation (qx, qy, qz, qw) has length 0.707107, not 1"));
  write_file(csv, "t_s,device,px,py,pz,qx,qy,qz,qw\n0,chest,0,1.2,0,0,0,0,1\n");
  EXPECT_THAT(error_of(scene), HasSubstr("devices.hmd.trace: '" + csv + "' has no rows for device 'hmd'"));
  write_file(csv, "t_s,device,px,py,pz,qx,qy,qz,qw\n0,waist,0,1.2,0,0,0,0,1\n");
  EXPECT_THAT(error_of(scene),
              HasSubstr(csv + ":2: unknown device 'waist' (this scenario has hmd, left_controller, right_controller, chest)"));
}

TEST(ScenarioToml, EventsNeedKnownDevicesAndComponents) {
  const auto event = [](const std::string& body) { return "[[events]]\nt_s = 1.0\n" + body; };
  EXPECT_EQ(error_of(event("kind = \"press\"\ndevice = \"right_hand\"\ncomponent = \"trigger/click\"\n")),
            scene_path() +
                ":4:10: events[0].device 'right_hand' is not a device of this scenario (left_controller, right_controller, chest)");
  EXPECT_THAT(error_of(event("kind = \"disconnect\"\ndevice = \"waist\"\n")),
              HasSubstr(":4:10: events[0].device 'waist' is not a device of this scenario (left_controller, "
                        "right_controller, chest; declare it under [[trackers]])"));
  EXPECT_THAT(error_of(event("kind = \"disconnect\"\ndevice = \"hmd\"\n")),
              HasSubstr(":4:10: events[0]: the hmd has no buttons and does not disconnect"));
  EXPECT_THAT(error_of(event("kind = \"press\"\ndevice = \"left_controller\"\ncomponent = \"trigger/pull\"\n")),
              HasSubstr(":5:13: events[0].component = \"trigger/pull\" is not one of system/click"));
  EXPECT_THAT(error_of(event("kind = \"press\"\ndevice = \"left_controller\"\ncomponent = \"trigger/value\"\n")),
              HasSubstr("events[0].component = \"trigger/value\" is not one of system/click"));  // analog: kind = "value"
  EXPECT_THAT(error_of(event("kind = \"value\"\ndevice = \"left_controller\"\ncomponent = \"trigger/value\"\n")),
              HasSubstr(":1:1: events[0] needs value"));
  EXPECT_THAT(error_of(event("kind = \"value\"\ndevice = \"left_controller\"\ncomponent = \"trigger/value\"\nvalue = -0.5\n")),
              HasSubstr(":6:9: events[0].value = -0.5 is out of range (0 to 1)"));
  EXPECT_THAT(error_of(event("kind = \"disconnect\"\ndevice = \"chest\"\nduration_s = 1\n")),
              HasSubstr(":5:1: unknown key 'duration_s' in events[0] (disconnect)"));
  EXPECT_THAT(error_of(event("kind = \"wiggle\"\ndevice = \"chest\"\n")),
              HasSubstr(":3:8: events[0].kind = \"wiggle\" is not one of press, value, disconnect, reconnect"));
  EXPECT_THAT(error_of("[[events]]\nkind = \"press\"\n"), HasSubstr(":1:1: events[0] needs t_s"));
}

TEST(ScenarioToml, ConnectionEventsMustAlternate) {
  EXPECT_EQ(error_of("[[events]]\nt_s = 1\nkind = \"reconnect\"\ndevice = \"chest\"\n"),
            scene_path() + ":1:1: events[0]: reconnect of 'chest' at 1 s, but it is connected then");
  // In time order, whatever the file's order: disconnect at 1 then at 2 with no reconnect.
  EXPECT_THAT(error_of("[[events]]\nt_s = 2\nkind = \"disconnect\"\ndevice = \"chest\"\n"
                       "[[events]]\nt_s = 1\nkind = \"disconnect\"\ndevice = \"chest\"\n"),
              HasSubstr(":1:1: events[0]: disconnect of 'chest' at 2 s, but it is disconnected then"));
}

}  // namespace
}  // namespace mesen::simxr::test
