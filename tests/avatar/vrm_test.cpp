// VRM 1.0 and 0.x: the humanoid, expressions (presets, binary, overrides), lookAt and MToon
// as the files say them, and VRM 0.x normalised to 1.0 (turned to +Z, binds per node).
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

const Expression& expression(const AvatarModel& m, std::string_view name) {
  const int i = m.find_expression(name);
  if (i < 0) throw std::runtime_error("no expression " + std::string(name));
  return m.expressions[static_cast<std::size_t>(i)];
}

TEST(Vrm1, HumanoidMetaAndLookAt) {
  const AvatarModel m = load_avatar_from_memory(vrm1_glb(), "test.vrm");
  EXPECT_EQ(m.format, AvatarFormat::vrm1);
  EXPECT_EQ(m.vrm_spec_version, "1.0");
  EXPECT_EQ(m.meta.name, "Test");
  EXPECT_EQ(m.meta.authors, std::vector<std::string>{"mesen"});
  EXPECT_EQ(m.humanoid.source, HumanoidSource::vrm1);
  EXPECT_EQ(m.humanoid.bone_count(), 17);
  EXPECT_EQ(m.humanoid.node(HumanoidBone::rightEye), kRightEye);
  EXPECT_FALSE(m.turned_to_face_plus_z);
  ASSERT_TRUE(m.look_at);
  EXPECT_EQ(m.look_at->type, LookAtType::bone);
  EXPECT_EQ(m.look_at->offset_from_head_bone_m, glm::vec3(0.0f, 0.06f, 0.05f));
  EXPECT_FLOAT_EQ(m.look_at->horizontal_inner.output_scale, 8.0f);
  EXPECT_FLOAT_EQ(m.look_at->vertical_up.input_max_deg, 60.0f);
}

TEST(Vrm1, ExpressionsWithBindsAndOverrides) {
  const AvatarModel m = load_avatar_from_memory(vrm1_glb(), "test.vrm");
  ASSERT_EQ(m.expressions.size(), 4u);
  EXPECT_TRUE(expression(m, "aa").is_preset);
  EXPECT_EQ(expression(m, "aa").morph_target_binds.at(0).index, 0);
  EXPECT_EQ(expression(m, "happy").override_blink, ExpressionOverride::block);
  EXPECT_EQ(expression(m, "happy").override_mouth, ExpressionOverride::blend);
  EXPECT_EQ(expression(m, "happy").material_color_binds.at(0).target_value, glm::vec4(1, 0, 0, 1));
  EXPECT_FALSE(expression(m, "wink").is_preset);
  EXPECT_TRUE(expression(m, "wink").is_binary);
}

TEST(Vrm1, WrongFieldTypesAreErrorsWithTheirPath) {
  std::string bones = vrm1_human_bones();
  bones.replace(bones.find("\"hips\": {\"node\": 1}"), 19, "\"hips\": {\"node\": \"1\"}");
  try {
    load_avatar_from_memory(vrm1_glb(vrm1_extension(bones)), "typed.vrm");
    FAIL() << "loaded";
  } catch (const AvatarError& e) {
    EXPECT_STREQ(e.what(),
                 "avatar file 'typed.vrm': VRMC_vrm.humanoid.humanBones.hips.node is a string, expected an integer");
  }
  std::string ext = vrm1_extension(vrm1_human_bones());
  ext.replace(ext.find("\"overrideBlink\": \"block\""), 24, "\"overrideBlink\": true");
  EXPECT_THROW(load_avatar_from_memory(vrm1_glb(ext), "typed.vrm"), AvatarError);
  ext = vrm1_extension(vrm1_human_bones());
  ext.replace(ext.find("\"expressions\": {"), 16, "\"expressions\": [], \"x\": {");
  EXPECT_THROW(load_avatar_from_memory(vrm1_glb(ext), "typed.vrm"), AvatarError);
}

TEST(Vrm1, MissingRequiredBoneAndNodeOutOfRange) {
  std::string bones = vrm1_human_bones();
  bones.replace(bones.find("\"hips\": {\"node\": 1}, "), 21, "");
  try {
    load_avatar_from_memory(vrm1_glb(vrm1_extension(bones)), "nohips.vrm");
    FAIL();
  } catch (const AvatarError& e) {
    EXPECT_NE(std::string(e.what()).find("lacks the required bone hips"), std::string::npos) << e.what();
  }
  bones = vrm1_human_bones();
  bones.replace(bones.find("\"hips\": {\"node\": 1}"), 19, "\"hips\": {\"node\": 99}");
  try {
    load_avatar_from_memory(vrm1_glb(vrm1_extension(bones)), "far.vrm");
    FAIL();
  } catch (const AvatarError& e) {
    EXPECT_NE(std::string(e.what()).find("hips.node is 99, but there are 18 nodes"), std::string::npos) << e.what();
  }
}

TEST(Vrm1, BindToAMissingTargetIsDroppedWithAWarning) {
  std::string ext = vrm1_extension(vrm1_human_bones());
  ext.replace(ext.find("\"index\": 0, \"weight\": 1.0"), 10, "\"index\": 7");
  const AvatarModel m = load_avatar_from_memory(vrm1_glb(ext), "bind.vrm");
  EXPECT_TRUE(expression(m, "aa").morph_target_binds.empty());
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_NE(m.warnings[0].find("binds node 0 target 7"), std::string::npos) << m.warnings[0];
}

TEST(Vrm0, TurnedToFacePlusZ) {
  const AvatarModel m = load_avatar_from_memory(vrm0_glb(), "old.vrm");
  EXPECT_EQ(m.format, AvatarFormat::vrm0);
  EXPECT_TRUE(m.turned_to_face_plus_z);
  const auto rest = rest_model_from_node(m);
  // In the file the left eye is at −X, in front at −Z; turned, at +X and +Z like VRM 1.0.
  EXPECT_NEAR(rest[kLeftEye][3].x, 0.03f, 1e-6f);
  EXPECT_NEAR(rest[kLeftEye][3].z, 0.08f, 1e-6f);
  EXPECT_NEAR(rest[kLeftUpperArm][3].x, 0.2f, 1e-6f);
  // The skinned strip turns with its joints: the rest skinning matrix is the turn itself.
  const EvaluatedPose pose = evaluate_pose(m, {});
  EXPECT_NEAR(pose.model_from_bind[0][0][0][0], -1.0f, 1e-6f);
  EXPECT_NEAR(pose.model_from_bind[0][0][2][2], -1.0f, 1e-6f);
  // Morph target 0 moves the top row toward the avatar's front, +Z once turned.
  const glm::vec3 delta = m.meshes[0].primitives[0].morph_targets[0].position_deltas_m[4];
  EXPECT_NEAR((pose.model_from_bind[0][1] * glm::vec4(delta, 0.0f)).z, 0.1f, 1e-6f);
}

TEST(Vrm0, BlendShapeGroupsBecomeExpressionsOnEveryNodeOfTheMesh) {
  const AvatarModel m = load_avatar_from_memory(vrm0_glb(), "old.vrm");
  const Expression& aa = expression(m, "aa");
  ASSERT_EQ(aa.morph_target_binds.size(), 2u);  // Body and Body2 both show mesh 0
  EXPECT_EQ(aa.morph_target_binds[0].node, kBody);
  EXPECT_EQ(aa.morph_target_binds[1].node, kTestNodeCount);
  EXPECT_FLOAT_EQ(aa.morph_target_binds[0].weight, 1.0f);                     // 100 → 1
  EXPECT_FLOAT_EQ(expression(m, "blink").morph_target_binds[0].weight, 0.5f);  // 50 → 0.5
  EXPECT_EQ(expression(m, "happy").material_color_binds.at(0).material, 0);   // joy → happy
  EXPECT_TRUE(expression(m, "lookLeft").is_preset);
  EXPECT_FALSE(expression(m, "Smile2").is_preset);
  EXPECT_TRUE(expression(m, "Smile2").is_binary);
  const EvaluatedPose pose = evaluate_pose(m, weights({{"aa", 1.0f}}));
  EXPECT_FLOAT_EQ(pose.morph_weights_by_node[kBody][0], 1.0f);
  EXPECT_FLOAT_EQ(pose.morph_weights_by_node[kTestNodeCount][0], 1.0f);
}

TEST(Vrm0, FirstPersonBecomesExpressionLookAt) {
  const AvatarModel m = load_avatar_from_memory(vrm0_glb(), "old.vrm");
  ASSERT_TRUE(m.look_at);
  EXPECT_EQ(m.look_at->type, LookAtType::expression);
  EXPECT_FLOAT_EQ(m.look_at->horizontal_outer.input_max_deg, 60.0f);
  EXPECT_FLOAT_EQ(m.look_at->horizontal_outer.output_scale, 0.8f);
  EXPECT_EQ(m.look_at->offset_from_head_bone_m, glm::vec3(0.0f, 0.06f, -0.04f));  // Unity z flipped
  // Looking 30° to the avatar's left: lookLeft = 0.8 × 30/60, through its bind to target 1.
  AvatarPose p;
  p.look = LookAngles{30.0f, 0.0f};
  const EvaluatedPose pose = evaluate_pose(m, p);
  EXPECT_FLOAT_EQ(pose.expression_weights[static_cast<std::size_t>(m.find_expression("lookLeft"))], 0.4f);
  EXPECT_FLOAT_EQ(pose.morph_weights_by_node[kBody][1], 0.4f);
}

TEST(Vrm0, MToonPropertiesApproximated) {
  const AvatarModel m = load_avatar_from_memory(vrm0_glb(), "old.vrm");
  ASSERT_TRUE(m.materials.at(0).mtoon);
  const MToon& t = *m.materials[0].mtoon;
  EXPECT_EQ(t.outline_width_mode, MToon::OutlineWidthMode::world_coordinates);
  EXPECT_FLOAT_EQ(t.outline_width_factor, 0.002f);  // 0.2 cm
  EXPECT_FLOAT_EQ(t.shade_color_factor.r, 1.0f);
  // three-vrm's migration with toony 0.5, shift 0: toony 0.5 + 0.5·0.5 = 0.75, shift −0.5.
  EXPECT_FLOAT_EQ(t.shading_toony_factor, 0.75f);
  EXPECT_FLOAT_EQ(t.shading_shift_factor, -0.5f);
}

}  // namespace
}  // namespace mesen::avatar
