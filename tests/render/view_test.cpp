// The projection against points placed on the field of view's edges by trigonometry, and
// look_at against the axes it must produce.
#include "mesen/render/view.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mesen::render {
namespace {

glm::vec3 ndc(const glm::mat4& clip_from_view_m, const glm::vec3& p_view) {
  const glm::vec4 c = clip_from_view_m * glm::vec4(p_view, 1.0f);
  return glm::vec3(c) / c.w;
}

TEST(ClipFromView, PutsTheFovEdgesOnTheClipEdgesWithYDown) {
  // An asymmetric eye as an HMD reports it: wider outwards than inwards.
  const Fov fov{-0.9f, 0.7f, 0.8f, -0.85f};
  const glm::mat4 m = clip_from_view(fov, 0.1f, 50.0f);
  const float z = -3.0f;  // 3 m in front
  EXPECT_NEAR(ndc(m, {std::tan(fov.angle_left_rad) * 3.0f, 0.0f, z}).x, -1.0f, 1e-5f);
  EXPECT_NEAR(ndc(m, {std::tan(fov.angle_right_rad) * 3.0f, 0.0f, z}).x, 1.0f, 1e-5f);
  EXPECT_NEAR(ndc(m, {0.0f, std::tan(fov.angle_up_rad) * 3.0f, z}).y, -1.0f, 1e-5f);  // Vulkan: up is −y
  EXPECT_NEAR(ndc(m, {0.0f, std::tan(fov.angle_down_rad) * 3.0f, z}).y, 1.0f, 1e-5f);
}

TEST(ClipFromView, MapsNearToDepthZeroAndFarToOne) {
  const glm::mat4 m = clip_from_view(Fov{}, 0.1f, 50.0f);
  EXPECT_NEAR(ndc(m, {0.0f, 0.0f, -0.1f}).z, 0.0f, 1e-6f);
  EXPECT_NEAR(ndc(m, {0.0f, 0.0f, -50.0f}).z, 1.0f, 1e-5f);
  EXPECT_LT(ndc(m, {0.0f, 0.0f, -1.0f}).z, ndc(m, {0.0f, 0.0f, -2.0f}).z);
}

TEST(SymmetricFov, WidensTheVerticalAngleByTheAspect) {
  const Fov fov = symmetric_fov(2.0f * std::atan(0.5f), 2.0f);
  EXPECT_NEAR(std::tan(fov.angle_up_rad), 0.5f, 1e-6f);
  EXPECT_NEAR(std::tan(fov.angle_right_rad), 1.0f, 1e-6f);
  EXPECT_NEAR(fov.angle_left_rad, -fov.angle_right_rad, 1e-7f);
}

TEST(LookAt, PointsMinusZAtTheTargetWithYUp) {
  const Pose pose = look_at({0.0f, 0.0f, 5.0f}, {0.0f, 0.0f, 0.0f});  // from +Z towards the origin
  const glm::vec3 forward = pose.orientation * glm::vec3(0.0f, 0.0f, -1.0f);
  const glm::vec3 up = pose.orientation * glm::vec3(0.0f, 1.0f, 0.0f);
  EXPECT_NEAR(forward.z, -1.0f, 1e-6f);
  EXPECT_NEAR(up.y, 1.0f, 1e-6f);
  // The origin lands 5 m straight ahead in the view's frame.
  const glm::vec4 origin_view = view_from_world(pose) * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  EXPECT_NEAR(origin_view.z, -5.0f, 1e-5f);
  EXPECT_NEAR(origin_view.x, 0.0f, 1e-6f);
  // From +X looking at the origin, right = forward × up = (−1,0,0) × (0,1,0) = (0,0,−1): world
  // +Z is on the view's left.
  const Pose side = look_at({4.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f});
  const glm::vec4 plus_z_view = view_from_world(side) * glm::vec4(0.0f, 0.0f, 1.0f, 1.0f);
  EXPECT_NEAR(plus_z_view.x, -1.0f, 1e-5f);
}

}  // namespace
}  // namespace mesen::render
