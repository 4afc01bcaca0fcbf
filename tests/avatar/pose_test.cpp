// AvatarPose → skinning matrices, morph weights and colours, checked against positions and
// weights worked out by hand from the test avatar's geometry and the VRM 1.0 rules.
#include <gtest/gtest.h>

#include "mesen/avatar/load.hpp"
#include "mesen/avatar/pose.hpp"
#include "test_files.hpp"

namespace mesen::avatar {
namespace {

using namespace test;

AvatarPose weights(std::map<std::string, float, std::less<>> w) {
  AvatarPose p;
  p.expression_weights = std::move(w);
  return p;
}

glm::vec3 skinned(const EvaluatedPose& pose, const Primitive& p, std::size_t v) {
  glm::vec4 out(0.0f);
  for (int k = 0; k < 4; ++k)
    out += p.weight_sets[0][v][k] * (pose.model_from_bind[0][p.joint_sets[0][v][k]] * glm::vec4(p.positions_m[v], 1.0f));
  return glm::vec3(out);
}

void expect_near(const glm::vec3& a, const glm::vec3& b, float tol = 1e-5f) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

class PoseTest : public testing::Test {
 protected:
  AvatarModel model = load_avatar_from_memory(vrm1_glb(), "test.vrm");
  const Primitive& strip() const { return model.meshes[0].primitives[0]; }
  float expression(const EvaluatedPose& p, const char* name) const {
    return p.expression_weights[static_cast<std::size_t>(model.find_expression(name))];
  }
};

TEST_F(PoseTest, RestPoseLeavesVerticesInPlace) {
  const EvaluatedPose pose = evaluate_pose(model, {});
  for (std::size_t v = 0; v < 6; ++v) expect_near(skinned(pose, strip(), v), strip().positions_m[v]);
}

TEST_F(PoseTest, SpineRotationMovesWhatItCarries) {
  AvatarPose p;
  p.set_rotation(HumanoidBone::spine, glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 0, 1)));
  const EvaluatedPose pose = evaluate_pose(model, p);
  // Spine at (0, 1.1, 0). Top right vertex (0.1, 1.2, 0) is 0.1 right and 0.1 up of it; 90°
  // about +Z takes (0.1, 0.1) to (−0.1, 0.1).
  expect_near(skinned(pose, strip(), 5), {-0.1f, 1.2f, 0.0f});
  // The middle row is half on hips, half on spine: (0.1, 1.1) → half of (0.1,1.1) + half of (0,1.2).
  expect_near(skinned(pose, strip(), 3), {0.05f, 1.15f, 0.0f});
  expect_near(skinned(pose, strip(), 1), strip().positions_m[1]);  // bottom row: hips only
  // The head rides on the spine: (0, 1.6) → (−0.5, 1.1).
  expect_near(glm::vec3(pose.model_from_node[kHead][3]), {-0.5f, 1.1f, 0.0f});
}

TEST_F(PoseTest, NormalisedRotationDoesNotDependOnTheFilesBoneAxes) {
  // The same skeleton with the hips' axes turned 90° about +X and the spine compensating, so
  // the rest pose is the same: a head turn must come out the same.
  AvatarModel odd = model;
  const glm::quat r = glm::angleAxis(glm::radians(90.0f), glm::vec3(1, 0, 0));
  odd.nodes[kHips].rotation = r;
  for (const int child : odd.nodes[kHips].children) {
    odd.nodes[static_cast<std::size_t>(child)].rotation = glm::inverse(r) * odd.nodes[static_cast<std::size_t>(child)].rotation;
    odd.nodes[static_cast<std::size_t>(child)].translation_m = glm::inverse(r) * odd.nodes[static_cast<std::size_t>(child)].translation_m;
  }
  AvatarPose p;
  p.set_rotation(HumanoidBone::spine, glm::angleAxis(glm::radians(30.0f), glm::vec3(0, 1, 0)));
  p.set_rotation(HumanoidBone::head, glm::angleAxis(glm::radians(20.0f), glm::vec3(1, 0, 0)));
  const EvaluatedPose a = evaluate_pose(model, p), b = evaluate_pose(odd, p);
  for (const int n : {kHead, kLeftEye, kLeftHand})
    for (int c = 0; c < 4; ++c)
      for (int k = 0; k < 4; ++k) EXPECT_NEAR(a.model_from_node[n][c][k], b.model_from_node[n][c][k], 1e-5f) << n;
}

TEST_F(PoseTest, ExpressionWeightsReachTheirMorphTargets) {
  const EvaluatedPose pose = evaluate_pose(model, weights({{"aa", 0.7f}, {"blink", 0.4f}}));
  EXPECT_FLOAT_EQ(pose.morph_weights_by_node[kBody][0], 0.7f);
  EXPECT_FLOAT_EQ(pose.morph_weights_by_node[kBody][1], 0.4f);
  EXPECT_TRUE(pose.morph_weights_by_node[kHips].empty());
}

TEST_F(PoseTest, BinaryExpressionSnaps) {
  EXPECT_FLOAT_EQ(evaluate_pose(model, weights({{"wink", 0.5f}})).morph_weights_by_node[kBody][1], 0.0f);
  EXPECT_FLOAT_EQ(evaluate_pose(model, weights({{"wink", 0.51f}})).morph_weights_by_node[kBody][1], 0.5f);
}

TEST_F(PoseTest, OverridesBlockBlinkAndBlendMouth) {
  // happy: overrideBlink block, overrideMouth blend (VRM 1.0 expressions.md).
  const EvaluatedPose pose =
      evaluate_pose(model, weights({{"happy", 0.25f}, {"blink", 1.0f}, {"aa", 1.0f}}));
  EXPECT_FLOAT_EQ(expression(pose, "blink"), 0.0f);  // blocked by any happy > 0
  EXPECT_FLOAT_EQ(expression(pose, "aa"), 0.75f);    // blended: 1 − 0.25
  EXPECT_FLOAT_EQ(expression(pose, "happy"), 0.25f);
  const EvaluatedPose none = evaluate_pose(model, weights({{"happy", 0.0f}, {"blink", 1.0f}}));
  EXPECT_FLOAT_EQ(expression(none, "blink"), 1.0f);
}

TEST_F(PoseTest, MaterialColourBindBlends) {
  // Skin (1, 0.8, 0.7, 1) toward red (1, 0, 0, 1) by happy's 0.5.
  const EvaluatedPose pose = evaluate_pose(model, weights({{"happy", 0.5f}}));
  EXPECT_FLOAT_EQ(pose.material_colors[0].color.g, 0.4f);
  EXPECT_FLOAT_EQ(pose.material_colors[0].color.b, 0.35f);
}

TEST_F(PoseTest, WeightsOutOfRangeAreClamped) {
  const EvaluatedPose pose = evaluate_pose(model, weights({{"aa", 3.0f}, {"blink", -1.0f}}));
  EXPECT_FLOAT_EQ(pose.morph_weights_by_node[kBody][0], 1.0f);
  EXPECT_FLOAT_EQ(pose.morph_weights_by_node[kBody][1], 0.0f);
}

// Yaw of a direction about +Y from +Z toward +X, and pitch up, in degrees.
float yaw_deg(const glm::vec3& d) { return glm::degrees(std::atan2(d.x, d.z)); }
float pitch_deg(const glm::vec3& d) { return glm::degrees(std::asin(d.y / glm::length(d))); }

TEST_F(PoseTest, BoneLookAtAppliesTheRangeMapsPerEye) {
  // Inner 90°→8°, outer 90°→12°, down 90°→10°, up 60°→15° (test_files.cpp).
  const LookAt& la = *model.look_at;
  auto eyes = eye_rotations(la, {45.0f, 0.0f});  // toward the avatar's left
  EXPECT_NEAR(yaw_deg(eyes[0] * glm::vec3(0, 0, 1)), 6.0f, 1e-4f);  // left eye outward: 12·45/90
  EXPECT_NEAR(yaw_deg(eyes[1] * glm::vec3(0, 0, 1)), 4.0f, 1e-4f);  // right eye inward: 8·45/90
  eyes = eye_rotations(la, {-45.0f, 0.0f});
  EXPECT_NEAR(yaw_deg(eyes[0] * glm::vec3(0, 0, 1)), -4.0f, 1e-4f);
  EXPECT_NEAR(yaw_deg(eyes[1] * glm::vec3(0, 0, 1)), -6.0f, 1e-4f);
  EXPECT_NEAR(pitch_deg(eye_rotations(la, {0.0f, 30.0f})[0] * glm::vec3(0, 0, 1)), 7.5f, 1e-4f);   // 15·30/60
  EXPECT_NEAR(pitch_deg(eye_rotations(la, {0.0f, 90.0f})[0] * glm::vec3(0, 0, 1)), 15.0f, 1e-4f);  // clipped at 60°
  EXPECT_NEAR(pitch_deg(eye_rotations(la, {0.0f, -45.0f})[0] * glm::vec3(0, 0, 1)), -5.0f, 1e-4f);

  // Through evaluate_pose: the left eye node's forward axis, with the head turned 20° left.
  AvatarPose p;
  p.look = LookAngles{45.0f, 0.0f};
  p.set_rotation(HumanoidBone::head, glm::angleAxis(glm::radians(20.0f), glm::vec3(0, 1, 0)));
  const EvaluatedPose pose = evaluate_pose(model, p);
  EXPECT_NEAR(yaw_deg(glm::vec3(pose.model_from_node[kLeftEye] * glm::vec4(0, 0, 1, 0))), 26.0f, 1e-3f);
}

TEST(LookAtExpressions, RangeMapsToWeights) {
  LookAt la;
  la.type = LookAtType::expression;
  la.horizontal_outer = {60.0f, 1.0f};
  la.vertical_up = {30.0f, 0.5f};
  la.vertical_down = {90.0f, 1.0f};
  auto w = look_at_expression_weights(la, {-30.0f, 15.0f});
  EXPECT_FLOAT_EQ(w["lookRight"], 0.5f);
  EXPECT_FLOAT_EQ(w["lookLeft"], 0.0f);
  EXPECT_FLOAT_EQ(w["lookUp"], 0.25f);
  EXPECT_FLOAT_EQ(w["lookDown"], 0.0f);
}

}  // namespace
}  // namespace mesen::avatar
