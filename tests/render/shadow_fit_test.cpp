// The shadow map's projection (shadow_fit.hpp) against the geometry it must hold: every corner
// of the scene's bounds inside the map and its depth range, depth growing along the light, and
// the texel size the map's side gives; a spot's perspective map covering its cone.
#include "shadow_fit.hpp"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace mesen::render {
namespace {

TEST(ShadowFit, EveryCornerOfTheBoundsIsInsideTheMap) {
  WorldBounds b;
  b.add({-4.0f, 0.0f, -3.0f});
  b.add({4.0f, 2.5f, 3.0f});
  const glm::vec3 travel(-1.0f, -3.0f, -2.0f);
  const ShadowProjection s = fit_shadow(travel, b, 2048);
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 corner((i & 1) ? 4.0f : -4.0f, (i & 2) ? 2.5f : 0.0f, (i & 4) ? 3.0f : -3.0f);
    const glm::vec4 t = s.texture_from_world * glm::vec4(corner, 1.0f);
    for (int c = 0; c < 3; ++c) {
      EXPECT_GT(t[c], 0.0f) << "corner " << i << " axis " << c;
      EXPECT_LT(t[c], 1.0f) << "corner " << i << " axis " << c;
    }
    EXPECT_FLOAT_EQ(t.w, 1.0f);  // orthographic
  }
}

TEST(ShadowFit, DepthGrowsAlongTheLight) {
  WorldBounds b;
  b.add(glm::vec3(-1.0f));
  b.add(glm::vec3(1.0f));
  const glm::vec3 travel = glm::normalize(glm::vec3(0.3f, -1.0f, 0.2f));
  const ShadowProjection s = fit_shadow(travel, b, 1024);
  const glm::vec4 near = s.texture_from_world * glm::vec4(-0.2f * travel, 1.0f);
  const glm::vec4 far = s.texture_from_world * glm::vec4(0.2f * travel, 1.0f);
  EXPECT_LT(near.z, far.z);
  // Along the light a point stays on the same texel.
  EXPECT_NEAR(near.x, far.x, 1e-5f);
  EXPECT_NEAR(near.y, far.y, 1e-5f);
}

TEST(ShadowFit, StraightDownWorksAndTexelsFollowTheMapSize) {
  WorldBounds b;
  b.add({-2.0f, 0.0f, -2.0f});
  b.add({2.0f, 1.0f, 2.0f});
  const ShadowProjection s = fit_shadow({0.0f, -1.0f, 0.0f}, b, 1000);
  // Seen from above the box is 4 m × 4 m, plus the 1% margin each side.
  EXPECT_NEAR(s.texel_m, 4.0f * 1.02f / 1000.0f, 1e-4f);
  const glm::vec4 centre = s.texture_from_world * glm::vec4(0.0f, 0.5f, 0.0f, 1.0f);
  EXPECT_NEAR(centre.x, 0.5f, 1e-5f);
  EXPECT_NEAR(centre.y, 0.5f, 1e-5f);
}

// A spot 3 m up shining straight down with a 30° cone over a 4 m × 1 m × 4 m box of scene.
ShadowProjection overhead_spot() {
  WorldBounds b;
  b.add({-2.0f, 0.0f, -2.0f});
  b.add({2.0f, 1.0f, 2.0f});
  return fit_spot_shadow({0.0f, 3.0f, 0.0f}, {0.0f, -2.0f, 0.0f}, glm::radians(30.0f), b, 512);
}

glm::vec3 in_texture(const ShadowProjection& s, const glm::vec3& p_world) {
  const glm::vec4 h = s.texture_from_world * glm::vec4(p_world, 1.0f);
  return glm::vec3(h) / h.w;
}

TEST(SpotShadowFit, TheBeamIsTheMapsCentreAndTheConeItsEdge) {
  const ShadowProjection s = overhead_spot();
  EXPECT_TRUE(s.perspective);
  const glm::vec3 below = in_texture(s, {0.0f, 0.0f, 0.0f});
  EXPECT_NEAR(below.x, 0.5f, 1e-5f);
  EXPECT_NEAR(below.y, 0.5f, 1e-5f);
  // On the floor 3 m below, the 30° cone's edge is 3·tan 30° from the centre: the map's edge.
  const glm::vec3 edge = in_texture(s, {3.0f * std::tan(glm::radians(30.0f)), 0.0f, 0.0f});
  EXPECT_NEAR(std::max(std::abs(edge.x - 0.5f), std::abs(edge.y - 0.5f)), 0.5f, 1e-4f);
  EXPECT_NEAR(s.texel_m, 2.0f * std::tan(glm::radians(30.0f)) / 512.0f, 1e-7f);
}

TEST(SpotShadowFit, DepthRunsFromTheNearPlaneToTheFarthestCorner) {
  const ShadowProjection s = overhead_spot();
  EXPECT_NEAR(in_texture(s, {0.0f, 3.0f - spot_shadow_near_m, 0.0f}).z, 0.0f, 1e-5f);
  const float mid = in_texture(s, {0.0f, 1.5f, 0.0f}).z, floor = in_texture(s, {0.0f, 0.0f, 0.0f}).z;
  EXPECT_GT(mid, 0.0f);
  EXPECT_LT(mid, floor);
  EXPECT_LT(floor, 1.0f) << "the floor, inside the bounds, is inside the depth range";
  EXPECT_GT(floor, 0.9f);
  const glm::vec4 behind = s.texture_from_world * glm::vec4(0.0f, 4.0f, 0.0f, 1.0f);
  EXPECT_LT(behind.w, 0.0f) << "behind the light";
}

TEST(SpotShadowFit, AWideConeIsCappedAt80Degrees) {
  WorldBounds b;
  b.add(glm::vec3(-1.0f));
  b.add(glm::vec3(1.0f));
  const ShadowProjection s = fit_spot_shadow({0.0f, 3.0f, 0.0f}, {0.0f, -1.0f, 0.0f}, glm::radians(90.0f), b, 100);
  EXPECT_NEAR(s.texel_m, 2.0f * std::tan(spot_shadow_max_half_angle_rad) / 100.0f, 1e-5f);
  const glm::vec3 p = in_texture(s, {1.0f, 0.0f, 0.5f});
  EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
}

}  // namespace
}  // namespace mesen::render
