// The body solver against geometry worked by hand, on the bundled host avatar in a seat at the
// world origin facing +Z: the calibrated eyes land on the avatar's; hands reach the grips within
// 1 cm inside the arm's reach, elbows bend out and down; the torso turns with the chest tracker
// (and no further than its limit); the head follows the headset in hmd mode and the gaze model in
// model mode; a lost hand is held, then eased to the lap; fingers curl with the trigger.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "mesen/avatar/load.hpp"
#include "mesen/show/body_solver.hpp"
#include "mesen/show/idle_motion.hpp"

namespace mesen::show {
namespace {

using avatar::HumanoidBone;
constexpr double kPi = 3.14159265358979323846;
constexpr double kFrameS = 1.0 / 90.0;

const avatar::AvatarModel& host() {
  static const avatar::AvatarModel model = avatar::load_avatar(std::string(MESEN_ASSETS_DIR) + "/avatars/host.vrm");
  return model;
}

glm::dquat yaw(double deg) { return glm::angleAxis(deg * kPi / 180.0, glm::dvec3(0, 1, 0)); }
glm::dquat pitch(double deg) { return glm::angleAxis(deg * kPi / 180.0, glm::dvec3(1, 0, 0)); }

// The seated performer of the calibration's defaults: eyes at (0, 1.2, 0) facing −Z, the chest
// tracker upright, the hands in front at the lap's height.
TrackingSample upright(double t_s = 0.0) {
  TrackingSample s;
  s.time_s = t_s;
  s.head = gaze::Pose{{0.0, 1.2, 0.0}, {1.0, 0.0, 0.0, 0.0}};
  s.chest = gaze::Pose{{0.0, 0.95, -0.1}, {1.0, 0.0, 0.0, 0.0}};
  s.left_grip = gaze::Pose{{-0.2, 0.85, -0.35}, pitch(-20.0)};
  s.right_grip = gaze::Pose{{0.2, 0.85, -0.35}, pitch(-20.0)};
  return s;
}

BodySetup seat_at_origin(HeadMode mode = HeadMode::hmd) {
  BodySetup setup;
  setup.world_from_seat_hips = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.5f, 0.0f));
  setup.head_mode = mode;
  return setup;
}

struct Posed {
  avatar::AvatarPose pose;
  avatar::EvaluatedPose evaluated;
  glm::dvec3 world(HumanoidBone bone) const {
    const glm::mat4 m = pose.world_from_model * evaluated.model_from_node[size_t(host().humanoid.node(bone))];
    return glm::dvec3(m[3]);
  }
  glm::dquat world_rotation(HumanoidBone bone) const {
    const glm::mat4 m = pose.world_from_model * evaluated.model_from_node[size_t(host().humanoid.node(bone))];
    return glm::normalize(glm::quat_cast(glm::dmat3(glm::normalize(glm::dvec3(m[0])), glm::normalize(glm::dvec3(m[1])),
                                                    glm::normalize(glm::dvec3(m[2])))));
  }
};

// Solves frames from t for seconds with the same sample (its time advanced), returns the last.
Posed settle(BodySolver& solver, TrackingSample sample, double& t, double seconds = 1.0,
             const gaze::GazeOutput* gaze = nullptr) {
  Posed p;
  for (const double end = t + seconds; t < end; t += kFrameS) {
    sample.time_s = t;
    p.pose = {};
    solver.solve(sample, gaze, p.pose);
  }
  p.evaluated = avatar::evaluate_pose(host(), p.pose);
  return p;
}

double angle_deg(const glm::dquat& a, const glm::dquat& b) {
  return 2.0 * std::acos(std::min(1.0, std::abs(glm::dot(a, b)))) * 180.0 / kPi;
}

TEST(BodySolver, TheCalibratedEyesAreTheAvatarsEyes) {
  BodySolver solver(host(), seat_at_origin());
  double t = 0.0;
  const Posed p = settle(solver, upright(), t);
  const glm::dvec3 eyes_world = glm::dvec3(solver.world_from_stage() * glm::dvec4(0.0, 1.2, 0.0, 1.0));
  const glm::dvec3 avatar_eyes = 0.5 * (p.world(HumanoidBone::leftEye) + p.world(HumanoidBone::rightEye));
  EXPECT_LT(glm::length(eyes_world - avatar_eyes), 0.01);
  // The stage's −Z is the seat's forward (+Z).
  const glm::dvec3 forward = glm::dvec3(solver.world_from_stage() * glm::dvec4(0.0, 0.0, -1.0, 0.0));
  EXPECT_NEAR(forward.z, 1.0, 1e-9);
  EXPECT_EQ(solver.tracked_count(), 4) << solver.status();
}

TEST(BodySolver, HandsReachTheGripsWithTheElbowsOutAndDown) {
  BodySolver solver(host(), seat_at_origin());
  double t = 0.0;
  TrackingSample s = upright();
  // The right hand raised in front of the face, the left one out to the side at chest height.
  s.right_grip = gaze::Pose{{0.12, 1.15, -0.38}, {1.0, 0.0, 0.0, 0.0}};
  s.left_grip = gaze::Pose{{-0.45, 0.95, -0.2}, yaw(30.0)};
  const Posed p = settle(solver, s, t);
  for (const auto& [hand, device, upper, lower] :
       {std::tuple{HumanoidBone::leftHand, BodyDevice::left_hand, HumanoidBone::leftUpperArm, HumanoidBone::leftLowerArm},
        std::tuple{HumanoidBone::rightHand, BodyDevice::right_hand, HumanoidBone::rightUpperArm, HumanoidBone::rightLowerArm}}) {
    EXPECT_LT(glm::length(p.world(hand) - solver.wrist_target_world(device)), 0.01) << avatar::bone_name(hand);
    // The elbow below the line from shoulder to wrist, and outward of it (the avatar's left is +X).
    const glm::dvec3 shoulder = p.world(upper), elbow = p.world(lower), wrist = p.world(hand);
    const glm::dvec3 mid = 0.5 * (shoulder + wrist);
    EXPECT_LT(elbow.y, mid.y) << avatar::bone_name(lower);
    const double outward = hand == HumanoidBone::leftHand ? 1.0 : -1.0;
    EXPECT_GT((elbow.x - mid.x) * outward, 0.0) << avatar::bone_name(lower);
  }
}

TEST(BodySolver, TheWristTurnsWithTheGrip) {
  BodySolver solver(host(), seat_at_origin());
  double t = 0.0;
  TrackingSample s = upright();
  const Posed before = settle(solver, s, t);
  s.right_grip->orientation = s.right_grip->orientation * glm::angleAxis(40.0 * kPi / 180.0, glm::dvec3(0, 0, 1));
  const Posed after = settle(solver, s, t);
  // The grip rolled 40° about its own axis; the hand bone turned by as much.
  EXPECT_NEAR(angle_deg(before.world_rotation(HumanoidBone::rightHand), after.world_rotation(HumanoidBone::rightHand)), 40.0, 1.0);
}

TEST(BodySolver, TheTorsoTurnsWithTheChestTrackerWithinItsLimit) {
  BodySolver solver(host(), seat_at_origin());
  double t = 0.0;
  TrackingSample s = upright();
  const Posed rest = settle(solver, s, t);
  s.chest->orientation = yaw(20.0);  // the performer turns 20° to their left
  const Posed turned = settle(solver, s, t);
  const glm::dquat upper_turn = turned.world_rotation(HumanoidBone::upperChest) *
                                glm::inverse(rest.world_rotation(HumanoidBone::upperChest));
  EXPECT_NEAR(angle_deg(upper_turn, glm::dquat(1, 0, 0, 0)), 20.0, 0.5);
  // Turning left on the stage (−Z towards −X) is the avatar turning to its own left (+Z towards +X).
  EXPECT_GT((upper_turn * glm::dvec3(0, 0, 1)).x, 0.3);
  // The hips stay on the seat.
  EXPECT_LT(glm::length(turned.world(HumanoidBone::hips) - rest.world(HumanoidBone::hips)), 1e-4);
  // Bent 80° forward, the torso stops at 60°.
  s.chest->orientation = pitch(-80.0);
  const Posed bent = settle(solver, s, t, 3.0);
  EXPECT_NEAR(angle_deg(bent.world_rotation(HumanoidBone::upperChest), rest.world_rotation(HumanoidBone::upperChest)), 60.0, 0.5);
}

TEST(BodySolver, HmdModeTurnsTheHeadWithTheHeadset) {
  BodySolver solver(host(), seat_at_origin(HeadMode::hmd));
  double t = 0.0;
  TrackingSample s = upright();
  const Posed rest = settle(solver, s, t);
  s.head->orientation = yaw(30.0);  // 30° to the left
  const Posed turned = settle(solver, s, t);
  const glm::dquat head_turn = turned.world_rotation(HumanoidBone::head) * glm::inverse(rest.world_rotation(HumanoidBone::head));
  EXPECT_NEAR(angle_deg(head_turn, glm::dquat(1, 0, 0, 0)), 30.0, 0.5);
  EXPECT_GT((head_turn * glm::dvec3(0, 0, 1)).x, 0.4);
  // The eyes: the gaze model's target (20° to the avatar's left) seen from the turned head.
  gaze::GazeOutput g;
  g.target_yaw_deg = 20.0;
  const Posed looking = settle(solver, s, t, 0.1, &g);
  ASSERT_TRUE(looking.pose.look.has_value());
  EXPECT_NEAR(looking.pose.look->yaw_deg, -10.0, 0.5);
}

TEST(BodySolver, ModelModeTurnsTheHeadWithTheGazeModel) {
  BodySolver solver(host(), seat_at_origin(HeadMode::model));
  double t = 0.0;
  TrackingSample s = upright();
  s.head->orientation = yaw(30.0);  // ignored by the model mode
  const Posed rest = settle(solver, s, t);
  gaze::GazeOutput g;
  g.head_yaw_deg = 15.0;
  g.left_eye.yaw_deg = g.right_eye.yaw_deg = 5.0;
  const Posed turned = settle(solver, s, t, 0.1, &g);
  const glm::dquat head_turn = turned.world_rotation(HumanoidBone::head) * glm::inverse(rest.world_rotation(HumanoidBone::head));
  EXPECT_NEAR(angle_deg(head_turn, glm::dquat(1, 0, 0, 0)), 15.0, 0.5);
  ASSERT_TRUE(turned.pose.look.has_value());
  EXPECT_NEAR(turned.pose.look->yaw_deg, 5.0, 1e-4);
}

TEST(BodySolver, ALostHandIsHeldThenEasedToTheLapAndEasedBack) {
  BodySolver solver(host(), seat_at_origin());
  double t = 0.0;
  TrackingSample s = upright();
  s.right_grip = gaze::Pose{{0.12, 1.15, -0.38}, {1.0, 0.0, 0.0, 0.0}};
  const Posed raised = settle(solver, s, t);
  const glm::dvec3 raised_wrist = solver.wrist_target_world(BodyDevice::right_hand);
  TrackingSample lost = s;
  lost.right_grip.reset();
  const Posed held = settle(solver, lost, t, 1.9);
  EXPECT_LT(glm::length(solver.wrist_target_world(BodyDevice::right_hand) - raised_wrist), 1e-9);
  EXPECT_EQ(solver.tracked_count(), 3);
  EXPECT_EQ(solver.status(), "tracked: 3/4 (right hand lost)");
  // After the hold and the ease, at rest in the lap: below the hips' height plus 30 cm.
  const Posed lap = settle(solver, lost, t, 1.0);
  EXPECT_LT(solver.wrist_target_world(BodyDevice::right_hand).y, lap.world(HumanoidBone::hips).y + 0.3);
  EXPECT_GT(glm::length(solver.wrist_target_world(BodyDevice::right_hand) - raised_wrist), 0.2);
  // Back: within half a second the hand is on the controller again.
  const Posed back = settle(solver, s, t, 0.6);
  EXPECT_LT(glm::length(back.world(HumanoidBone::rightHand) - raised_wrist), 0.01);
  EXPECT_EQ(solver.tracked_count(), 4);
  (void)raised;
  (void)held;
}

TEST(BodySolver, ALostChestTrackerLeavesTheTorsoToTheHeadsetsYaw) {
  BodySolver solver(host(), seat_at_origin());
  double t = 0.0;
  TrackingSample s = upright();
  const Posed rest = settle(solver, s, t);
  s.chest.reset();
  s.head->orientation = yaw(30.0);
  const Posed fallback = settle(solver, s, t, 3.0);
  const glm::dquat turn = fallback.world_rotation(HumanoidBone::upperChest) * glm::inverse(rest.world_rotation(HumanoidBone::upperChest));
  EXPECT_NEAR(angle_deg(turn, glm::dquat(1, 0, 0, 0)), 30.0, 0.5);
  EXPECT_FALSE(solver.tracked(BodyDevice::chest));
}

TEST(BodySolver, FingersCurlWithTheTriggerAndTheSqueeze) {
  BodySolver solver(host(), seat_at_origin());
  double t = 0.0;
  TrackingSample s = upright();
  const Posed open = settle(solver, s, t, 0.1);
  s.right.trigger = 1.0;
  const Posed trigger = settle(solver, s, t, 0.1);
  const double index_deg = angle_deg(open.world_rotation(HumanoidBone::rightIndexIntermediate),
                                     trigger.world_rotation(HumanoidBone::rightIndexIntermediate));
  EXPECT_NEAR(index_deg, 55.0 + 80.0, 1.0);
  EXPECT_NEAR(angle_deg(open.world_rotation(HumanoidBone::rightMiddleIntermediate),
                        trigger.world_rotation(HumanoidBone::rightMiddleIntermediate)),
              0.0, 0.5);
  // Curled toward the palm (the right palm faces the grip's −X... at rest it faces down-in).
  const glm::dvec3 tip = trigger.world(HumanoidBone::rightIndexDistal), knuckle = trigger.world(HumanoidBone::rightIndexProximal);
  const glm::dvec3 open_tip = open.world(HumanoidBone::rightIndexDistal);
  EXPECT_GT(glm::length(open_tip - tip), 0.02);
  (void)knuckle;
}

// Another seat's body as the studio forwards it: the world sample one solver makes, solved by a
// solver elsewhere that knows nothing of the performer's calibration, gives the same bones.
TEST(BodySolver, AWorldSampleSolvedElsewhereGivesTheSameBody) {
  TrackingSample s = upright();
  s.head->position_m = {0.05, 1.0, 0.3};  // a performer calibrated somewhere else on their stage
  s.chest->position_m = {0.05, 0.75, 0.2};
  BodySetup placed = seat_at_origin();
  placed.calibration = calibrate(s);
  placed.calibration.arm_span_m = 0.0;  // the same avatar size at both ends (SeatState says it)
  s.chest->orientation = yaw(15.0);
  s.right_grip = gaze::Pose{{0.17, 0.95, -0.08}, pitch(30.0)};
  BodySolver own(host(), placed), remote(host(), seat_at_origin());
  avatar::AvatarPose here, there;
  for (double t = 0.0; t < 1.0; t += kFrameS) {
    s.time_s = t;
    here = {};
    there = {};
    own.solve(s, nullptr, here);
    remote.solve_world(own.to_world(s), nullptr, there);
  }
  for (size_t b = 0; b < here.bone_rotations.size(); ++b) {
    ASSERT_EQ(here.bone_rotations[b].has_value(), there.bone_rotations[b].has_value()) << b;
    if (here.bone_rotations[b]) {  // float rotations: a few hundredths of a degree apart at most
      EXPECT_LT(angle_deg(glm::dquat(*here.bone_rotations[b]), glm::dquat(*there.bone_rotations[b])), 0.1)
          << avatar::bone_name(avatar::HumanoidBone(b));
    }
  }
}

TEST(Calibration, RoundTripsThroughItsFile) {
  TrackingSample s = upright();
  s.head->orientation = yaw(10.0);
  s.chest->orientation = yaw(12.0) * pitch(5.0);
  s.left_grip->position_m = {-0.8, 1.1, 0.0};
  s.right_grip->position_m = {0.8, 1.1, 0.0};
  const Calibration c = calibrate(s);
  EXPECT_NEAR(c.facing_yaw_deg, 10.0, 1e-9);
  EXPECT_NEAR(c.arm_span_m, 1.6, 1e-9);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "mesen_calibration_test";
  std::filesystem::remove_all(dir);
  const std::filesystem::path file = calibration_path(dir, "alice");
  EXPECT_EQ(file, dir / "mesen" / "performers" / "alice.toml");
  write_calibration(file, "alice", c);
  const Calibration back = read_calibration(file);
  EXPECT_LT(glm::length(back.eyes_stage_m - c.eyes_stage_m), 1e-12);
  EXPECT_NEAR(back.facing_yaw_deg, c.facing_yaw_deg, 1e-12);
  EXPECT_LT(glm::length(back.tracker_in_torso.position_m - c.tracker_in_torso.position_m), 1e-12);
  EXPECT_LT(angle_deg(back.tracker_in_torso.orientation, c.tracker_in_torso.orientation), 1e-6);
  EXPECT_NEAR(back.arm_span_m, 1.6, 1e-12);
  EXPECT_FALSE(std::filesystem::exists(file.string() + ".partial"));
  std::filesystem::remove_all(dir);
}

TEST(Calibration, ACalibratedTorsoIsUprightAndTheAvatarScaledByTheSpan) {
  TrackingSample s = upright();
  s.chest->orientation = yaw(12.0) * pitch(5.0);  // the tracker strapped on crooked
  s.left_grip->position_m = {-0.9, 1.1, 0.0};
  s.right_grip->position_m = {0.9, 1.1, 0.0};
  BodySetup setup = seat_at_origin();
  setup.calibration = calibrate(s);
  BodySolver solver(host(), setup);
  EXPECT_GT(solver.avatar_scale(), 1.0);
  EXPECT_LE(solver.avatar_scale(), 1.25);
  BodySolver plain(host(), seat_at_origin());
  double t = 0.0, t2 = 0.0;
  const Posed calibrated = settle(solver, s, t);
  const Posed reference = settle(plain, upright(), t2);
  EXPECT_LT(angle_deg(calibrated.world_rotation(HumanoidBone::upperChest), reference.world_rotation(HumanoidBone::upperChest)), 0.1);
}

TEST(Calibration, BadFilesAndNamesAreRefusedByName) {
  EXPECT_THROW(calibration_path("/tmp", "../etc"), std::invalid_argument);
  EXPECT_THROW(calibration_path("/tmp", ""), std::invalid_argument);
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "mesen_bad_calibration.toml";
  {
    std::ofstream(file) << "eyes_stage_m = [0, 1.2]\n";
  }
  try {
    read_calibration(file);
    ADD_FAILURE() << "read a bad calibration";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("eyes_stage_m"), std::string::npos) << e.what();
  }
  std::filesystem::remove(file);
  EXPECT_THROW(calibrate(TrackingSample{}), std::invalid_argument);
}

}  // namespace
}  // namespace mesen::show

namespace mesen::show {
namespace {

TEST(IdleMotion, BreathesAndSwaysWithinItsBounds) {
  double largest_deg = 0.0;
  glm::quat first{1, 0, 0, 0};
  bool moved = false;
  for (double t = 0.0; t < 30.0; t += 0.05) {
    avatar::AvatarPose pose;
    add_idle_motion(pose, t, 0.3);
    ASSERT_TRUE(pose.bone_rotations[size_t(avatar::HumanoidBone::spine)].has_value());
    const glm::quat q = *pose.bone_rotations[size_t(avatar::HumanoidBone::spine)] *
                        *pose.bone_rotations[size_t(avatar::HumanoidBone::chest)];
    const double deg = 2.0 * std::acos(std::min(1.0f, std::abs(q.w))) * 180.0 / kPi;
    largest_deg = std::max(largest_deg, deg);
    if (t == 0.0) first = q;
    moved = moved || std::abs(glm::dot(q, first)) < 0.99999f;
  }
  EXPECT_TRUE(moved);
  EXPECT_LT(largest_deg, 3.5);  // ±1.2° breath, ±1.5° yaw, ±0.8° roll, combined
  EXPECT_GT(largest_deg, 1.0);
  // The same time and phase, the same pose (deterministic); another phase, another pose.
  avatar::AvatarPose a, b, c;
  add_idle_motion(a, 7.0, 0.3);
  add_idle_motion(b, 7.0, 0.3);
  add_idle_motion(c, 7.0, 1.3);
  EXPECT_EQ(*a.bone_rotations[size_t(avatar::HumanoidBone::spine)], *b.bone_rotations[size_t(avatar::HumanoidBone::spine)]);
  EXPECT_NE(*a.bone_rotations[size_t(avatar::HumanoidBone::spine)], *c.bone_rotations[size_t(avatar::HumanoidBone::spine)]);
}

}  // namespace
}  // namespace mesen::show
