// Which draws a view can see (avatar_frame.hpp's in_view): a box wholly outside a plane of every
// view's clip volume is left out, anything touching one is kept.
#include "cube_bounds.hpp"
#include "avatar_frame.hpp"
#include "mesen/render/view.hpp"

#include <gtest/gtest.h>

#include <array>

namespace mesen::render {
namespace {

using test::cube;

// A camera at the origin looking down −Z with a 90° field of view, 0.1 to 20 m.
glm::mat4 camera(const glm::vec3& at_m = glm::vec3(0.0f)) {
  Pose pose;
  pose.position_m = at_m;
  const Fov fov = symmetric_fov(glm::radians(90.0f), 1.0f);
  return clip_from_view(fov, 0.1f, 20.0f) * view_from_world(pose);
}

TEST(ViewCulling, KeepsWhatIsInFrontAndTouchingTheEdges) {
  const std::array<glm::mat4, 1> one{camera()};
  EXPECT_TRUE(in_view(cube({0.0f, 0.0f, -5.0f}, 0.5f), one));
  // Its centre 45.5° off the axis, its near edge inside the 45° half angle.
  EXPECT_TRUE(in_view(cube({5.3f, 0.0f, -5.0f}, 0.5f), one));
  EXPECT_TRUE(in_view(cube({0.0f, 0.0f, 0.0f}, 0.5f), one)) << "round the eye";
  EXPECT_TRUE(in_view(WorldBounds{}, one)) << "unknown bounds are never culled";
}

TEST(ViewCulling, LeavesOutWhatIsBehindBesideOrBeyond) {
  const std::array<glm::mat4, 1> one{camera()};
  EXPECT_FALSE(in_view(cube({0.0f, 0.0f, 5.0f}, 0.5f), one));   // behind
  EXPECT_FALSE(in_view(cube({8.0f, 0.0f, -5.0f}, 0.5f), one));  // 58° to the side
  EXPECT_FALSE(in_view(cube({0.0f, 9.0f, -5.0f}, 0.5f), one));  // above
  EXPECT_FALSE(in_view(cube({0.0f, 0.0f, -30.0f}, 0.5f), one));  // past the far plane
}

TEST(ViewCulling, AStereoPairKeepsWhatEitherEyeSees) {
  // Two cameras 10 m apart: a box in front of the second only.
  const std::array<glm::mat4, 2> pair{camera(), camera({10.0f, 0.0f, 0.0f})};
  EXPECT_TRUE(in_view(cube({10.0f, 0.0f, -2.0f}, 0.2f), pair));
  EXPECT_FALSE(in_view(cube({10.0f, 0.0f, -2.0f}, 0.2f), std::span(pair).first(1)));
}

}  // namespace
}  // namespace mesen::render
