// The camera rigs of the bundled set and of made-up seatings: the 180° rule, the framing at the
// upper third line, the soft follow of a head.
#include "mesen/broadcast/camera_rigs.hpp"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace mesen::broadcast {
namespace {

const show::StudioSet& bundled_set() {
  static const show::StudioSet set = show::load_studio_set(std::string(MESEN_ASSETS_DIR) + "/set/studio.glb");
  return set;
}

// A seated head: 0.65 m above the seat's hips.
std::vector<glm::vec3> bundled_heads() {
  std::vector<glm::vec3> heads;
  for (const glm::mat4& hips : bundled_set().world_from_seat_hips) heads.push_back(glm::vec3(hips[3]) + glm::vec3(0, 0.65f, 0));
  return heads;
}

// Which side of the line a → b a point is on, seen from above.
float side_of(const glm::vec3& a, const glm::vec3& b, const glm::vec3& p) {
  return (b.x - a.x) * (p.z - a.z) - (b.z - a.z) * (p.x - a.x);
}

TEST(CameraRigs, TheBundledSetHasEveryShotOfTwoSeats) {
  const std::vector<CameraRig> rigs = camera_rigs(camera_presets(bundled_set()), bundled_heads());
  std::vector<std::string> names;
  for (const CameraRig& rig : rigs) names.push_back(shot_name(rig.shot));
  EXPECT_EQ(names, (std::vector<std::string>{"wide", "twoshot", "audience", "closeup-a", "ots-a", "closeup-b", "ots-b", "free"}));
  EXPECT_EQ(rig_of(rigs, Shot{ShotKind::over_shoulder, 1}).follows_seat, 1);
  EXPECT_THROW(rig_of(rigs, Shot{ShotKind::closeup, 2}), std::runtime_error);
}

TEST(CameraRigs, EveryCameraKeepsToTheAudiencesSideOfTheLine) {
  const std::vector<glm::vec3> heads = bundled_heads();
  const std::vector<CameraRig> rigs = camera_rigs(camera_presets(bundled_set()), heads);
  const float wide_side = side_of(heads[0], heads[1], rig_of(rigs, Shot{ShotKind::wide}).position_m);
  ASSERT_NE(wide_side, 0.0f);
  for (const CameraRig& rig : rigs)
    EXPECT_GT(side_of(heads[0], heads[1], rig.position_m) * wide_side, 0.0f) << shot_name(rig.shot);
}

TEST(CameraRigs, AFollowingCameraSeesItsPerformerNotTheBackOfTheOther) {
  const std::vector<glm::vec3> heads = bundled_heads();
  const std::vector<CameraRig> rigs = camera_rigs(camera_presets(bundled_set()), heads);
  for (const CameraRig& rig : rigs) {
    if (rig.follows_seat < 0) continue;
    const glm::vec3& shown = heads[size_t(rig.follows_seat)];
    const glm::vec3& other = heads[size_t(1 - rig.follows_seat)];
    // Nearer the one it shows than the one it looks past (an over-the-shoulder shot sits behind
    // the other, so compare along the line between them).
    const glm::vec3 line = glm::normalize(shown - other);
    EXPECT_LT(glm::dot(rig.position_m - other, line), glm::dot(shown - other, line)) << shot_name(rig.shot);
    EXPECT_GT(glm::distance(rig.position_m, shown), 0.8f) << shot_name(rig.shot);
  }
}

TEST(CameraRigs, ThreeSeatsGetAShotEachOnTheAudiencesSide) {
  std::vector<CameraPreset> presets = {{"wide", {{0.0f, 1.5f, 6.0f}, glm::quat(1, 0, 0, 0)}, 0.8f}};
  const std::vector<glm::vec3> heads = {{-1.2f, 1.2f, 0.0f}, {1.2f, 1.2f, 0.0f}, {0.0f, 1.2f, -0.8f}};
  const std::vector<CameraRig> rigs = camera_rigs(presets, heads);
  EXPECT_EQ(rigs.size(), 2u + 3u * 2u + 1u);  // wide, audience, a close-up and an over-the-shoulder per seat, free
  for (const CameraRig& rig : rigs) EXPECT_GT(rig.position_m.z, -0.8f) << shot_name(rig.shot);
  EXPECT_THROW(camera_rigs({}, heads), std::runtime_error);
}

TEST(CameraRigs, TheHeadSitsOnTheUpperThirdLine) {
  const glm::vec3 camera{0.3f, 1.0f, 2.0f}, head{-0.2f, 1.3f, -0.5f};
  const float yfov = 0.6f;
  const glm::quat aim = aim_at_upper_third(camera, head, yfov);
  const glm::vec3 in_view = glm::inverse(aim) * (head - camera);
  ASSERT_LT(in_view.z, 0.0f);
  const float ndc_y = (in_view.y / -in_view.z) / std::tan(yfov / 2.0f);
  const float ndc_x = in_view.x / -in_view.z;
  EXPECT_NEAR(ndc_y, 1.0f / 3.0f, 1e-4f);
  EXPECT_NEAR(ndc_x, 0.0f, 1e-4f);
  // And level: the camera's right stays horizontal.
  EXPECT_NEAR((aim * glm::vec3(1, 0, 0)).y, 0.0f, 1e-5f);
}

TEST(CameraRigs, TheFreeCameraFliesWhereItLooksAndNeverRollsOver) {
  std::vector<CameraRig> rigs = camera_rigs(camera_presets(bundled_set()), bundled_heads());
  CameraRig& free = rigs.back();
  ASSERT_EQ(free.shot, Shot{ShotKind::free});
  const glm::vec3 start = free.position_m;
  const glm::vec3 forward = *free.fixed_orientation * glm::vec3(0, 0, -1);
  fly(free, Fly{1.0f, 0, 0, 0, 0}, 2.0);  // 2 s forward at 1 m/s
  EXPECT_NEAR(glm::distance(free.position_m, start + 2.0f * forward), 0.0f, 1e-5f);
  // A quarter turn to the left at 45°/s: the view now points where its left was.
  const glm::vec3 left = *free.fixed_orientation * glm::vec3(-1, 0, 0);
  fly(free, Fly{0, 0, 0, 45.0f, 0}, 2.0);
  const glm::vec3 turned = *free.fixed_orientation * glm::vec3(0, 0, -1);
  EXPECT_NEAR(glm::dot(glm::normalize(glm::vec3(turned.x, 0, turned.z)), glm::normalize(glm::vec3(left.x, 0, left.z))), 1.0f, 1e-4f);
  // Pitching up for a long time stops at 80°, level across (no roll).
  fly(free, Fly{0, 0, 0, 0, 45.0f}, 10.0);
  const glm::vec3 up_view = *free.fixed_orientation * glm::vec3(0, 0, -1);
  EXPECT_NEAR(std::asin(up_view.y) * 57.29578f, 80.0f, 0.01f);
  EXPECT_NEAR((*free.fixed_orientation * glm::vec3(1, 0, 0)).y, 0.0f, 1e-5f);
}

TEST(HeadFollow, ReachesAMovedHeadWithoutOvershootAndSmoothsJitter) {
  HeadFollow follow(0.8);
  follow.reset({0, 0, 0});
  float previous = 0.0f;
  for (int k = 0; k < 90; ++k) {  // 3 s at 30 Hz toward a head 10 cm to the side
    const float x = follow.follow({0.1f, 0, 0}, 1.0 / 30.0).x;
    EXPECT_GE(x, previous - 1e-7f);
    EXPECT_LE(x, 0.1f + 1e-6f);
    previous = x;
  }
  EXPECT_NEAR(previous, 0.1f, 1e-3f);
  // ±5 mm of tracking noise frame to frame comes through as well under a millimetre.
  HeadFollow steady(0.8);
  steady.reset({0, 0, 0});
  float largest = 0.0f;
  for (int k = 0; k < 300; ++k) largest = std::max(largest, std::abs(steady.follow({k % 2 ? 0.005f : -0.005f, 0, 0}, 1.0 / 30.0).x));
  EXPECT_LT(largest, 0.001f);
}

}  // namespace
}  // namespace mesen::broadcast
