// The performer's view, end to end: `mesen participant --solo` on the simulated headset through
// the stock loader, with the core validation layer and Vulkan validation on. The performer sits,
// turns the head 30° left, raises the right hand in front of the face, looks down; the captured
// eye images show the other avatar's head where its head bone projects, the own right hand where
// the controller is, and, looking down, the own body and the set through where the own head is.
// Where things should be is computed here from the poses (the seat, the calibration the
// participant takes on its first frame, the simulated eyes), not read from the run.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>

#include <png.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "mesen/render/png_file.hpp"
#include "mesen/render/view.hpp"
#include "mesen/show/body_solver.hpp"
#include "participant_run.hpp"
#include "showrender/show_scene.hpp"

namespace mesen::app::test {
namespace {

using avatar::HumanoidBone;
constexpr double kPi = 3.14159265358979323846;
constexpr uint32_t kEyeWidthPx = 320, kEyeHeightPx = 356;
constexpr double kHeadHeightM = 1.2;  // the seated head on the simulated stage

// 20 Hz: captures at frames 20, 40, 60 and 80 (t = 0.95, 1.95, 2.95, 3.95 s), each after the
// pose has been still for half a second.
void write_scenario(const std::filesystem::path& file) {
  std::ofstream(file) << R"(seat = "a"
[display]
rate_hz = 20
eye_width_px = 320
eye_height_px = 356
[capture]
every_frames = 20
[devices.hmd]
motion = "keyframes"
keyframes = [
  { t_s = 0.0, position = [0.0, 1.2, 0.0] },
  { t_s = 1.0, position = [0.0, 1.2, 0.0] },
  { t_s = 1.4, position = [0.0, 1.2, 0.0], yaw_deg = 30 },
  { t_s = 2.0, position = [0.0, 1.2, 0.0], yaw_deg = 30 },
  { t_s = 2.4, position = [0.0, 1.2, 0.0] },
  { t_s = 3.0, position = [0.0, 1.2, 0.0] },
  { t_s = 3.4, position = [0.0, 1.2, 0.0], pitch_deg = -60 },
]
[devices.left_controller]
motion = "still"
position = [-0.2, 0.8, -0.3]
pitch_deg = -30
[devices.right_controller]
motion = "keyframes"
keyframes = [
  { t_s = 0.0, position = [0.2, 0.8, -0.3], pitch_deg = -30 },
  { t_s = 2.0, position = [0.2, 0.8, -0.3], pitch_deg = -30 },
  { t_s = 2.4, position = [0.08, 1.12, -0.32], pitch_deg = 60 },
  { t_s = 3.0, position = [0.08, 1.12, -0.32], pitch_deg = 60 },
  { t_s = 3.4, position = [0.2, 0.8, -0.3], pitch_deg = -30 },
]
)";
}

struct Frames {
  ParticipantRun run;
  std::filesystem::path dir;
  std::array<render::RgbaImage, 4> images;  // frames 20, 40, 60, 80
};

Frames run_view(const std::string& name, const std::vector<std::string>& extra_args) {
  const std::filesystem::path dir = fresh_dir(name);
  write_scenario(dir / "scenario.toml");
  std::vector<std::string> args = {"participant", "--solo", "--frames", "80", "--validation"};
  args.insert(args.end(), extra_args.begin(), extra_args.end());
  Frames f;
  auto env = simulated_headset(dir / "scenario.toml", dir);
  env["MESEN_SIMXR_CAPTURE_DEPTH"] = "1";  // the depth layer the participant submits, beside each frame
  f.run = run_mesen(args, env);
  f.dir = dir;
  for (int i = 0; i < 4; ++i) {
    const std::filesystem::path png = dir / ("frame_0000" + std::to_string(20 * (i + 1)) + ".png");
    if (std::filesystem::exists(png)) f.images[size_t(i)] = render::read_png(png.string());
  }
  return f;
}

const Frames& both_avatars() {
  static const Frames f = run_view("view_both", {});
  return f;
}
const Frames& own_avatar_alone() {
  static const Frames f = run_view("view_alone", {"--avatar", bundled_avatar_paths()[0]});
  return f;
}

// Where the participant puts the performer's stage: the first frame's head (the LOCAL origin)
// calibrated onto seat a's avatar's eyes.
struct World {
  ShowModels models = load_show_models(bundled_set_path(), bundled_avatar_paths());
  show::BodySolver body = [&] {
    show::TrackingSample first;
    first.head = gaze::Pose{};
    show::BodySetup setup;
    setup.world_from_seat_hips = models.set.world_from_seat_hips[0];
    setup.calibration = show::calibrate(first);
    return show::BodySolver(models.avatars[0], setup);
  }();
};
const World& world() {
  static const World w;
  return w;
}

// LOCAL is the head at t = 0: a pose on the simulated stage less (0, 1.2, 0).
glm::dvec3 local_from_stage(const glm::dvec3& p) { return p - glm::dvec3(0.0, kHeadHeightM, 0.0); }

// The pixel of a world point in one eye (0 left, 1 right) of the side-by-side capture, for a
// head turned by yaw and pitch (degrees, the simulated stage's: yaw left, pitch up).
// Where a world point lands in an eye: x, y in pixels of the side-by-side capture, and its depth
// as the renderer writes it (0 at the near plane, 1 at the far one).
glm::dvec3 project(const glm::dvec3& world_m, int eye, double yaw_deg, double pitch_deg) {
  const glm::dquat head = glm::angleAxis(yaw_deg * kPi / 180.0, glm::dvec3(0, 1, 0)) *
                          glm::angleAxis(pitch_deg * kPi / 180.0, glm::dvec3(1, 0, 0));
  const glm::dvec3 eye_local = head * glm::dvec3(eye == 0 ? -0.0315 : 0.0315, 0.0, 0.0);
  const glm::dmat4& world_from_stage = world().body.world_from_stage();
  render::Pose pose;
  pose.position_m = glm::vec3(world_from_stage * glm::dvec4(eye_local, 1.0));
  pose.orientation = glm::quat(glm::quat_cast(glm::dmat3(world_from_stage)) * head);
  const float half_h = float(std::atan(double(kEyeWidthPx) / double(kEyeHeightPx)));
  const render::Fov fov{-half_h, half_h, float(kPi / 4), -float(kPi / 4)};
  const glm::vec4 clip = render::clip_from_view(fov, 0.05f, 100.0f) * render::view_from_world(pose) * glm::vec4(glm::vec3(world_m), 1.0f);
  const glm::dvec3 ndc = glm::dvec3(clip) / double(clip.w);
  return {(ndc.x * 0.5 + 0.5) * kEyeWidthPx + eye * kEyeWidthPx, (ndc.y * 0.5 + 0.5) * kEyeHeightPx, ndc.z};
}

glm::dvec2 pixel_of(const glm::dvec3& world_m, int eye, double yaw_deg, double pitch_deg) {
  return glm::dvec2(project(world_m, eye, yaw_deg, pitch_deg));
}

// A 16-bit grey PNG (simxr's depth capture: depth 0…1 as 0…65535), value for value.
std::vector<uint16_t> read_grey16(const std::filesystem::path& path, uint32_t& width, uint32_t& height) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  std::vector<uint16_t> grey;
  if (png_image_begin_read_from_file(&image, path.c_str()) == 0) {
    ADD_FAILURE() << path << ": " << image.message;
    return grey;
  }
  image.format = PNG_FORMAT_LINEAR_Y;
  width = image.width;
  height = image.height;
  grey.resize(size_t{width} * height);
  if (png_image_finish_read(&image, nullptr, grey.data(), 0, nullptr) == 0) ADD_FAILURE() << image.message;
  return grey;
}

glm::dvec3 bone_world(size_t seat, HumanoidBone bone, const avatar::AvatarPose& pose) {
  const avatar::AvatarModel& model = world().models.avatars[seat];
  const avatar::EvaluatedPose e = avatar::evaluate_pose(model, pose);
  return glm::dvec3(pose.world_from_model * e.model_from_node[size_t(model.humanoid.node(bone))][3]);
}

int difference(const render::RgbaImage& a, const render::RgbaImage& b, int x, int y) {
  int d = 0;
  for (int c = 0; c < 3; ++c) d += std::abs(int(a.pixel(uint32_t(x), uint32_t(y))[c]) - int(b.pixel(uint32_t(x), uint32_t(y))[c]));
  return d;
}

// Every pixel within radius of p differs between a and b by more than a few levels.
void expect_covered(const render::RgbaImage& a, const render::RgbaImage& b, glm::dvec2 p, int radius, const std::string& what) {
  ASSERT_EQ(a.width_px, 2 * kEyeWidthPx) << what;
  ASSERT_EQ(b.width_px, 2 * kEyeWidthPx) << what;
  const int x0 = int(std::lround(p.x)), y0 = int(std::lround(p.y));
  ASSERT_TRUE(x0 - radius >= 0 && x0 + radius < int(a.width_px) && y0 - radius >= 0 && y0 + radius < int(a.height_px))
      << what << " projects off the picture, at " << p.x << ", " << p.y;
  for (int y = y0 - radius; y <= y0 + radius; ++y)
    for (int x = x0 - radius; x <= x0 + radius; ++x) EXPECT_GT(difference(a, b, x, y), 12) << what << " at " << x << ", " << y;
}

void expect_clean_run(const ParticipantRun& run) {
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("Vulkan validation: 0 messages"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("VUID-"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("Error"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("session 1: FOCUSED"), std::string::npos) << run.output;
  // The first frame is the runtime's SYNCHRONIZED one, which it asks not to be drawn.
  EXPECT_TRUE(std::regex_search(run.output, std::regex("frames: 79 drawn of 80, 0 missed at 20 Hz"))) << run.output;
}

TEST(ParticipantView, RunsCleanUnderBothValidationLayers) {
  expect_clean_run(both_avatars().run);
  expect_clean_run(own_avatar_alone().run);
  EXPECT_NE(both_avatars().run.output.find("Core Validation output type"), std::string::npos)
      << "the core validation layer did not load:\n" << both_avatars().run.output;
}

TEST(ParticipantView, TheOtherAvatarsHeadIsWhereItsHeadBoneProjects) {
  // The other seat's head, seated; the conversation turns it about this bone's own joint, which
  // moves it by a centimetre or two at most (a pixel or two here).
  const std::vector<avatar::AvatarPose> seated = seated_poses(world().models, {});
  const glm::dvec3 head_m = bone_world(1, HumanoidBone::head, seated[1]);
  for (int eye = 0; eye < 2; ++eye) {
    // Looking ahead (frame 20) and 30° to the left (frame 40): the head is where it projects,
    // in both eyes, and so far from where it was that the view plainly followed the head.
    const glm::dvec2 ahead = pixel_of(head_m, eye, 0.0, 0.0), turned = pixel_of(head_m, eye, 30.0, 0.0);
    expect_covered(both_avatars().images[0], own_avatar_alone().images[0], ahead, 2, "the head ahead, eye " + std::to_string(eye));
    expect_covered(both_avatars().images[1], own_avatar_alone().images[1], turned, 2, "the head turned, eye " + std::to_string(eye));
    EXPECT_GT(std::abs(turned.x - ahead.x), 60.0);
    // And nothing of it 30 cm above the head bone: the head ends below there. (Beside the head
    // its shadow on the chair's back differs too, so only above is clear of it.)
    for (const glm::dvec3 off : {glm::dvec3(0.0, 0.3, 0.0)}) {
      const glm::dvec2 p = pixel_of(head_m + off, eye, 0.0, 0.0);
      EXPECT_LE(difference(both_avatars().images[0], own_avatar_alone().images[0], int(p.x), int(p.y)), 12)
          << "beside the head, eye " << eye << " at " << p.x << ", " << p.y;
    }
  }
}

// XR_KHR_composition_layer_depth: the depth submitted with the frame puts the other avatar's face
// between its head bone and 15 cm nearer (the face is in front of the bone), in both eyes.
TEST(ParticipantView, TheSubmittedDepthHoldsTheOtherAvatarsDistance) {
  uint32_t width = 0, height = 0;
  const std::vector<uint16_t> depth = read_grey16(both_avatars().dir / "depth_000020.png", width, height);
  ASSERT_EQ(width, 2 * kEyeWidthPx);
  ASSERT_EQ(height, kEyeHeightPx);
  const std::vector<avatar::AvatarPose> seated = seated_poses(world().models, {});
  const glm::dvec3 head_m = bone_world(1, HumanoidBone::head, seated[1]);
  for (int eye = 0; eye < 2; ++eye) {
    const glm::dvec3 bone = project(head_m, eye, 0.0, 0.0);
    const glm::dvec3 eye_m = glm::dvec3(world().body.world_from_stage() * glm::dvec4(eye == 0 ? -0.0315 : 0.0315, 0, 0, 1));
    const glm::dvec3 nearer = project(head_m + 0.15 * glm::normalize(eye_m - head_m), eye, 0.0, 0.0);
    const double measured = depth[size_t(std::lround(bone.y)) * width + size_t(std::lround(bone.x))] / 65535.0;
    EXPECT_GE(measured, nearer.z - 1e-4) << "eye " << eye;
    EXPECT_LE(measured, bone.z + 1e-4) << "eye " << eye;
    // The set behind the head is farther: the depth is the avatar's, not the clear value.
    EXPECT_LT(measured, 0.9999) << "eye " << eye;
  }
}

// Joined to a studio instead of solo, the other seat is drawn from the studio's states (its body
// solved from them, as nobody has joined it: seated), where its head bone projects, in both eyes.
// A real-clock headset (the studio runs on real time), the head still, 40 frames.
TEST(ParticipantView, JoinedToAStudioTheOtherSeatIsDrawnFromItsStates) {
  Studio studio({});
  ASSERT_GT(studio.port, 0) << studio.output;
  const std::filesystem::path dir = fresh_dir("view_studio");
  std::ofstream(dir / "scenario.toml") << R"(seat = "a"
clock = "real"
[display]
rate_hz = 20
eye_width_px = 320
eye_height_px = 356
[capture]
every_frames = 40
[session]
stop_after_frames = 41
[devices.hmd]
motion = "still"
position = [0.0, 1.2, 0.0]
)";
  const ParticipantRun run = run_mesen({"participant", "--studio", "127.0.0.1:" + std::to_string(studio.port), "--performer",
                                        "alice", "--validation"},
                                       simulated_headset(dir / "scenario.toml", dir));
  studio.stop();
  ASSERT_EQ(run.exit_code, 0) << run.output;
  ASSERT_NE(run.output.find("studio: joined"), std::string::npos) << run.output;
  const render::RgbaImage joined = render::read_png((dir / "frame_000040.png").string());
  const std::vector<avatar::AvatarPose> seated = seated_poses(world().models, {});
  const glm::dvec3 head_m = bone_world(1, HumanoidBone::head, seated[1]);
  for (int eye = 0; eye < 2; ++eye)
    expect_covered(joined, own_avatar_alone().images[0], pixel_of(head_m, eye, 0.0, 0.0), 2,
                   "the studio's seat b, eye " + std::to_string(eye));
}

TEST(ParticipantView, TheOwnRightHandIsWhereTheControllerIsWhenRaised) {
  const glm::dvec3 grip_world = glm::dvec3(world().body.world_from_stage() *
                                           glm::dvec4(local_from_stage({0.08, 1.12, -0.32}), 1.0));
  for (int eye = 0; eye < 2; ++eye) {
    // Frame 60 (raised) against frame 20 (in the lap), the head ahead in both.
    expect_covered(both_avatars().images[2], both_avatars().images[0], pixel_of(grip_world, eye, 0.0, 0.0), 2,
                   "the raised right hand, eye " + std::to_string(eye));
  }
}

TEST(ParticipantView, LookingDownShowsTheOwnBodyAndNotTheOwnHead) {
  const render::RgbaImage& down = both_avatars().images[3];
  ASSERT_EQ(down.width_px, 2 * kEyeWidthPx);
  // The set's table top (white, lit) shows through where the own head is: it is not drawn.
  const glm::dvec2 table = pixel_of({0.0, 0.56, 0.42}, 0, 0.0, -60.0);
  const uint8_t* t = down.pixel(uint32_t(table.x), uint32_t(table.y));
  EXPECT_GT(int(t[0]) + t[1] + t[2], 3 * 150) << "the table top at " << table.x << ", " << table.y << " is (" << int(t[0])
                                              << ", " << int(t[1]) << ", " << int(t[2]) << ")";
  // The own thighs: the knees' pixels are the own avatar's (navy trousers), not the seat (red)
  // or the floor behind them.
  avatar::AvatarPose own;
  show::BodySolver body = world().body;
  show::TrackingSample s;
  s.head = gaze::Pose{};
  body.solve(s, nullptr, own);
  for (const HumanoidBone knee : {HumanoidBone::leftLowerLeg, HumanoidBone::rightLowerLeg}) {
    const glm::dvec3 knee_m = bone_world(0, knee, own) + glm::dvec3(0.0, 0.06, 0.0);  // the top of the knee
    const glm::dvec2 p = pixel_of(knee_m, 0, 0.0, -60.0);
    const uint8_t* k = down.pixel(uint32_t(p.x), uint32_t(p.y));
    EXPECT_GT(int(k[2]), int(k[0]) + 10) << avatar::bone_name(knee) << " at " << p.x << ", " << p.y << ": (" << int(k[0])
                                          << ", " << int(k[1]) << ", " << int(k[2]) << ")";
    EXPECT_LT(int(k[0]) + k[1] + k[2], 3 * 110) << avatar::bone_name(knee);
  }
}

}  // namespace
}  // namespace mesen::app::test
