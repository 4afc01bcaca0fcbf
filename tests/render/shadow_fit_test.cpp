// The shadow map's projection (shadow_fit.hpp) against the geometry it must hold: every corner
// of the scene's bounds inside the map and its depth range, depth growing along the light, and
// the texel size the map's side gives.
#include "shadow_fit.hpp"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace mesen::render
