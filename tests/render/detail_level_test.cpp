// Which level of detail a pass draws (detail_level.hpp): a metre's pixels where the box is
// nearest the eye, through perspective and orthographic projections; the coarse level only where
// its error comes to at most the pass's pixels, never where the eye is inside or behind.
#include "cube_bounds.hpp"
#include "detail_level.hpp"
#include "mesen/render/view.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace mesen::render {
namespace {

using test::cube;

// A camera at the origin looking down −Z, a 30° vertical field of view on 1280×720.
constexpr glm::vec2 kTargetPx{1280.0f, 720.0f};
glm::mat4 camera() {
  const Fov fov = symmetric_fov(glm::radians(30.0f), kTargetPx.x / kTargetPx.y);
  return clip_from_view(fov, 0.05f, 100.0f) * view_from_world(Pose{});
}
// The focal length in pixels: a metre at distance d spans focal / d pixels on the axis.
const float kFocalPx = 0.5f * kTargetPx.y / std::tan(glm::radians(15.0f));

TEST(DetailLevel, AMetresPixelsAreTheFocalLengthOverTheNearestCornersDistance) {
  // A small box on the axis: about focal / distance (its near face a little nearer).
  EXPECT_NEAR(pixels_per_metre(cube({0.0f, 0.0f, -3.0f}, 0.01f), camera(), kTargetPx), kFocalPx / 2.99f, 2.0f);
  // Twice as far, half as many.
  EXPECT_NEAR(pixels_per_metre(cube({0.0f, 0.0f, -6.0f}, 0.01f), camera(), kTargetPx), kFocalPx / 5.99f, 1.0f);
  // A box the eye is in, or one behind it: no bound.
  EXPECT_TRUE(std::isinf(pixels_per_metre(cube({0.0f, 0.0f, 0.0f}, 0.5f), camera(), kTargetPx)));
  EXPECT_TRUE(std::isinf(pixels_per_metre(cube({0.0f, 0.0f, 3.0f}, 0.5f), camera(), kTargetPx)));
  // An orthographic map 4 m across on 1024 px: 256 px a metre wherever the box is.
  const glm::mat4 ortho{glm::vec4(0.5f, 0.0f, 0.0f, 0.0f), glm::vec4(0.0f, 0.5f, 0.0f, 0.0f),
                        glm::vec4(0.0f, 0.0f, 0.1f, 0.0f), glm::vec4(0.0f, 0.0f, 0.5f, 1.0f)};
  EXPECT_NEAR(pixels_per_metre(cube({1.0f, -0.5f, 2.0f}, 0.3f), ortho, glm::vec2(1024.0f)), 256.0f, 1e-3f);
}

TEST(DetailLevel, TheCoarseLevelWhereItsErrorIsAtMostThePassesPixels) {
  GpuPrimitive prim;
  prim.coarse_index_count = 300;
  const std::array<glm::mat4, 1> views{camera()};
  const DetailChoice two_pixels{views, kTargetPx, 2.0f};
  // coarse_level_error_m at 3.5 m is under 2 px; at 1.4 m (across the table) over.
  ASSERT_LT(coarse_level_error_m * kFocalPx / 3.5f, 2.0f);
  EXPECT_TRUE(draws_coarse(prim, cube({0.0f, 0.0f, -3.8f}, 0.3f), two_pixels));
  EXPECT_FALSE(draws_coarse(prim, cube({0.0f, 0.0f, -1.4f}, 0.3f), two_pixels));
  // Any view of a stereo pair that is too near keeps the full level.
  const std::array<glm::mat4, 2> pair{camera(), camera() * glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, 2.5f))};
  EXPECT_FALSE(draws_coarse(prim, cube({0.0f, 0.0f, -3.8f}, 0.3f), DetailChoice{pair, kTargetPx, 2.0f}));
  // No coarse level, no pixels allowed, or no bounds: the full level.
  EXPECT_FALSE(draws_coarse(GpuPrimitive{}, cube({0.0f, 0.0f, -3.8f}, 0.3f), two_pixels));
  EXPECT_FALSE(draws_coarse(prim, cube({0.0f, 0.0f, -3.8f}, 0.3f), DetailChoice{views, kTargetPx, 0.0f}));
  EXPECT_FALSE(draws_coarse(prim, WorldBounds{}, two_pixels));
}

}  // namespace
}  // namespace mesen::render
