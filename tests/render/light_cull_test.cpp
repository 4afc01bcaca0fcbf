// Light culling (light_cull.hpp) against KHR_lights_punctual's own falloff: a light left out of a
// draw's list must bring nothing anywhere in the draw's box.
#include "cube_bounds.hpp"
#include "light_cull.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <cmath>
#include <random>

namespace mesen::render {
namespace {

using test::cube;

PunctualLight spot_down(const glm::vec3& position_m, float outer_deg) {
  PunctualLight l;
  l.position_world = position_m;
  l.spot = true;
  l.beam_world = {0.0f, -1.0f, 0.0f};
  l.inner_cone_rad = 0.0f;
  l.outer_cone_rad = glm::radians(outer_deg);
  return l;
}

// KHR_lights_punctual: the spot falloff's t > 0 and the range window > 0 at p.
bool lights_point(const PunctualLight& l, const glm::vec3& p_m) {
  const glm::vec3 d = p_m - l.position_world;
  const float distance = glm::length(d);
  if (l.range_m > 0.0f && distance >= l.range_m) return false;
  if (!l.spot || distance == 0.0f) return true;
  return glm::dot(d / distance, glm::normalize(l.beam_world)) > std::cos(l.outer_cone_rad);
}

TEST(LightCull, ASpotReachesTheFloorUnderItAndNotFarToTheSide) {
  const PunctualLight spot = spot_down({0.0f, 3.0f, 0.0f}, 30.0f);
  EXPECT_TRUE(light_reaches(spot, cube({0.0f, 0.0f, 0.0f}, 0.5f)));
  // 5 m to the side of 3 m down is 59° off the beam; the box spans under 10° from the spot.
  EXPECT_FALSE(light_reaches(spot, cube({5.0f, 0.0f, 0.0f}, 0.5f)));
  // Behind the spot (above it).
  EXPECT_FALSE(light_reaches(spot, cube({0.0f, 6.0f, 0.0f}, 0.5f)));
}

TEST(LightCull, ABoxThatHoldsTheLightIsReached) {
  EXPECT_TRUE(light_reaches(spot_down({0.0f, 0.0f, 0.0f}, 10.0f), cube({0.0f, 0.0f, 0.0f}, 0.2f)));
}

TEST(LightCull, RangeEndsTheLight) {
  PunctualLight point;
  point.range_m = 2.0f;
  EXPECT_FALSE(light_reaches(point, cube({4.0f, 0.0f, 0.0f}, 0.5f)));  // nearest corner 3.5 m away
  EXPECT_TRUE(light_reaches(point, cube({2.2f, 0.0f, 0.0f}, 0.5f)));
  point.range_m = 0.0f;  // unlimited
  EXPECT_TRUE(light_reaches(point, cube({400.0f, 0.0f, 0.0f}, 0.5f)));
}

TEST(LightCull, AnEmptyBoxGetsEveryLight) {
  EXPECT_TRUE(light_reaches(spot_down({0.0f, 3.0f, 0.0f}, 5.0f), WorldBounds{}));
}

TEST(LightCull, ListsTheReachingLightsInOrderFourBitsEach) {
  const std::vector<PunctualLight> lights = {spot_down({9.0f, 3.0f, 0.0f}, 20.0f), spot_down({0.0f, 3.0f, 0.0f}, 20.0f),
                                             PunctualLight{}, spot_down({-9.0f, 3.0f, 0.0f}, 20.0f),
                                             spot_down({0.2f, 3.0f, 0.0f}, 20.0f)};
  const DrawLights got = lights_reaching(lights, cube({0.0f, 0.0f, 0.0f}, 0.5f));
  ASSERT_EQ(got.count, 3u);
  EXPECT_EQ(got.packed, 1u | (2u << 4) | (4u << 8));
  const DrawLights all = every_light(8);
  EXPECT_EQ(all.count, 8u);
  EXPECT_EQ(all.packed, 0x76543210u);
}

// Random spots and boxes: wherever a light is culled, no point of the box (a grid of 5³ points
// over it) is lit by KHR_lights_punctual's formula.
TEST(LightCull, ACulledLightLightsNoPointOfTheBox) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> coordinate(-4.0f, 4.0f), half(0.05f, 1.0f), cone(2.0f, 89.0f);
  int culled = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    PunctualLight l = spot_down({coordinate(rng), coordinate(rng), coordinate(rng)}, cone(rng));
    l.beam_world = glm::normalize(glm::vec3(coordinate(rng), coordinate(rng), coordinate(rng)) + glm::vec3(1e-3f));
    l.range_m = trial % 3 == 0 ? 0.0f : 1.0f + half(rng) * 4.0f;
    const glm::vec3 centre{coordinate(rng), coordinate(rng), coordinate(rng)};
    const float h = half(rng);
    if (light_reaches(l, cube(centre, h))) continue;
    ++culled;
    for (int i = 0; i <= 4; ++i)
      for (int j = 0; j <= 4; ++j)
        for (int k = 0; k <= 4; ++k) {
          const glm::vec3 p = centre + h * (glm::vec3(i, j, k) / 2.0f - glm::vec3(1.0f));
          ASSERT_FALSE(lights_point(l, p)) << "trial " << trial;
        }
  }
  EXPECT_GT(culled, 500);  // the test tests something: most random pairs are apart
}

}  // namespace
}  // namespace mesen::render
