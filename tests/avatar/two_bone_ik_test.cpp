// Two-bone IK: the end reaches the target, bone lengths hold, the elbow bends toward the pole,
// and the deltas reproduce the positions (an arm of 0.3 m + 0.25 m).
#include <gtest/gtest.h>

#include "mesen/avatar/two_bone_ik.hpp"

namespace mesen::avatar {
namespace {

const TwoBoneChain kArm{{0.2f, 1.4f, 0.0f}, {0.5f, 1.4f, 0.0f}, {0.75f, 1.4f, 0.0f}};  // straight out to +X

void expect_near(const glm::vec3& a, const glm::vec3& b, float tol = 1e-4f) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(TwoBoneIk, ReachesTargetKeepsLengthsBendsToPole) {
  const glm::vec3 target{0.45f, 1.2f, 0.25f};
  const glm::vec3 pole{0.4f, 0.9f, -0.3f};  // elbow down and back
  const TwoBoneIkResult r = solve_two_bone_ik(kArm, target, pole);
  EXPECT_TRUE(r.reached);
  expect_near(r.end_m, target);
  EXPECT_NEAR(glm::length(r.mid_m - kArm.root_m), 0.3f, 1e-5f);
  EXPECT_NEAR(glm::length(r.end_m - r.mid_m), 0.25f, 1e-5f);
  // The elbow is on the pole's side of the shoulder-target line, in their plane.
  const glm::vec3 axis = glm::normalize(target - kArm.root_m);
  const glm::vec3 elbow_off = (r.mid_m - kArm.root_m) - glm::dot(r.mid_m - kArm.root_m, axis) * axis;
  const glm::vec3 pole_off = (pole - kArm.root_m) - glm::dot(pole - kArm.root_m, axis) * axis;
  EXPECT_NEAR(glm::dot(glm::normalize(elbow_off), glm::normalize(pole_off)), 1.0f, 1e-4f);
  // Applying the deltas to the original chain gives the same joints.
  const glm::vec3 mid = kArm.root_m + r.root_delta * (kArm.mid_m - kArm.root_m);
  const glm::vec3 end = mid + r.mid_delta * (r.root_delta * (kArm.end_m - kArm.mid_m));
  expect_near(mid, r.mid_m);
  expect_near(end, r.end_m);
}

TEST(TwoBoneIk, OutOfReachPointsStraightAtTheTarget) {
  const TwoBoneIkResult r = solve_two_bone_ik(kArm, {0.2f, 1.4f, 2.0f}, {0.2f, 1.0f, 0.0f});
  EXPECT_FALSE(r.reached);
  expect_near(r.mid_m, {0.2f, 1.4f, 0.3f});
  expect_near(r.end_m, {0.2f, 1.4f, 0.55f});
}

TEST(TwoBoneIk, LawOfCosinesElbowAngle) {
  // Target 0.4 m away: the elbow's inner angle is acos((0.3² + 0.25² − 0.4²) / (2·0.3·0.25)).
  const TwoBoneIkResult r = solve_two_bone_ik(kArm, {0.6f, 1.4f, 0.0f}, {0.4f, 1.0f, 0.0f});
  const glm::vec3 upper = kArm.root_m - r.mid_m, lower = r.end_m - r.mid_m;
  const float inner = std::acos(glm::dot(upper, lower) / (glm::length(upper) * glm::length(lower)));
  EXPECT_NEAR(inner, std::acos((0.09f + 0.0625f - 0.16f) / (2.0f * 0.3f * 0.25f)), 1e-4f);
  EXPECT_LT(r.mid_m.y, 1.4f);  // the pole is below: the elbow drops
}

TEST(TwoBoneIk, DegenerateInputsStayFinite) {
  const TwoBoneIkResult r = solve_two_bone_ik(kArm, kArm.root_m, kArm.root_m);
  EXPECT_TRUE(std::isfinite(r.mid_m.x) && std::isfinite(r.end_m.y));
  const TwoBoneIkResult z = solve_two_bone_ik({{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}, {1, 0, 0}, {0, 1, 0});
  EXPECT_TRUE(std::isfinite(z.end_m.x));
}

}  // namespace
}  // namespace mesen::avatar
