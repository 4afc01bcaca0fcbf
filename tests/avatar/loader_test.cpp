// What the loader reads from valid files: mesh data, skins, plain glTF humanoids, and the known
// traps (more than 256 joints, JOINTS_1/WEIGHTS_1, morph targets over several primitives).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "gltf_builder.hpp"
#include "mesen/avatar/load.hpp"
#include "mesen/avatar/pose.hpp"
#include "mesen/avatar/summary.hpp"
#include "test_files.hpp"

namespace mesen::avatar {
namespace {

using namespace test;

AvatarModel load(const std::vector<std::uint8_t>& bytes, const LoadOptions& options = {}) {
  return load_avatar_from_memory(bytes, "test.glb", options);
}

TEST(AvatarLoader, ReadsTheSkinnedStrip) {
  const AvatarModel m = load(plain_glb());
  ASSERT_EQ(m.meshes.size(), 1u);
  const Primitive& p = m.meshes[0].primitives.at(0);
  EXPECT_EQ(p.positions_m.size(), 6u);
  EXPECT_EQ(p.indices.size(), 12u);
  EXPECT_EQ(p.positions_m[5], glm::vec3(0.1f, 1.2f, 0.0f));
  ASSERT_EQ(p.joint_sets.size(), 1u);
  EXPECT_EQ(p.joint_sets[0][2], glm::u16vec4(0, 1, 0, 0));
  EXPECT_EQ(p.weight_sets[0][2], glm::vec4(0.5f, 0.5f, 0.0f, 0.0f));
  ASSERT_EQ(p.morph_targets.size(), 2u);
  EXPECT_EQ(p.morph_targets[0].position_deltas_m[4], glm::vec3(0.0f, 0.0f, 0.1f));
  EXPECT_EQ(m.meshes[0].target_names, (std::vector<std::string>{"up", "mid"}));
  ASSERT_EQ(m.skins.size(), 1u);
  EXPECT_EQ(m.skins[0].joints, (std::vector<int>{kHips, kSpine}));
  EXPECT_FLOAT_EQ(m.skins[0].joint_from_bind[1][3].y, -1.1f);
  EXPECT_EQ(m.nodes[kSpine].parent, kHips);
  EXPECT_EQ(m.nodes[kBody].morph_weights, (std::vector<float>{0.0f, 0.0f}));
  EXPECT_EQ(m.materials.at(0).base_color_factor, glm::vec4(1.0f, 0.8f, 0.7f, 1.0f));
  EXPECT_TRUE(m.warnings.empty()) << m.warnings.front();
}

TEST(AvatarLoader, TextGltfWithDataUriReadsTheSame) {
  GltfBuilder b;
  const TestAvatar a = make_test_avatar(b);
  const std::string text = b.gltf_text(a.members);
  const AvatarModel m = load_avatar_from_memory(std::vector<std::uint8_t>(text.begin(), text.end()), "strip.gltf");
  EXPECT_EQ(m.meshes.at(0).primitives.at(0).positions_m.size(), 6u);
}

TEST(AvatarLoader, PlainGltfMapsBonesByNameWithEyeLookAt) {
  const AvatarModel m = load(plain_glb(true));
  EXPECT_EQ(m.format, AvatarFormat::gltf);
  EXPECT_EQ(m.humanoid.source, HumanoidSource::bone_names);
  EXPECT_EQ(m.humanoid.bone_count(), 17);
  EXPECT_TRUE(m.humanoid.missing_required().empty());
  EXPECT_EQ(m.humanoid.node(HumanoidBone::leftLowerArm), kLeftLowerArm);
  ASSERT_TRUE(m.look_at.has_value());
  EXPECT_EQ(m.look_at->type, LookAtType::bone);
  // Eyes at (±0.03, 0.05, 0.08) from the head: the origin is their midpoint.
  EXPECT_NEAR(m.look_at->offset_from_head_bone_m.y, 0.05f, 1e-6f);
  EXPECT_NEAR(m.look_at->offset_from_head_bone_m.z, 0.08f, 1e-6f);
  EXPECT_FLOAT_EQ(m.look_at->horizontal_outer.map(20.0f), 20.0f);  // no range maps: the angle itself
}

TEST(AvatarLoader, PlainGltfWithoutEyesHasNoLookAt) {
  const AvatarModel m = load(plain_glb(false));
  EXPECT_FALSE(m.humanoid.has_eyes());
  EXPECT_TRUE(m.humanoid.has(HumanoidBone::head));
  EXPECT_FALSE(m.look_at.has_value());
}

TEST(AvatarLoader, MappingFileOverridesNames) {
  LoadOptions o;
  o.humanoid_mapping = parse_humanoid_mapping("hips = Spine  # deliberately odd\nhead = LeftEye\n", "map.txt");
  const AvatarModel m = load(plain_glb(), o);
  EXPECT_EQ(m.humanoid.source, HumanoidSource::mapping_file);
  EXPECT_EQ(m.humanoid.node(HumanoidBone::hips), kSpine);
  EXPECT_EQ(m.humanoid.node(HumanoidBone::head), kLeftEye);
  EXPECT_EQ(m.humanoid.bone_count(), 2);
  o.humanoid_mapping = parse_humanoid_mapping("hips = NoSuchNode\n", "map.txt");
  try {
    load(plain_glb(), o);
    FAIL();
  } catch (const AvatarError& e) {
    EXPECT_NE(std::string(e.what()).find("bone map 'map.txt' maps hips to node 'NoSuchNode'"), std::string::npos) << e.what();
  }
}

TEST(AvatarLoader, MappingFileErrorsNameTheLine) {
  EXPECT_THROW(parse_humanoid_mapping("hips = A\nnot a mapping\n", "m.txt"), AvatarError);
  try {
    parse_humanoid_mapping("hips = A\nelbow = B\n", "m.txt");
  } catch (const AvatarError& e) {
    EXPECT_NE(std::string(e.what()).find("bone map 'm.txt', line 2: 'elbow' is not a VRM 1.0 humanoid bone"),
              std::string::npos) << e.what();
  }
}

// A chain of `joints` nodes, each 1 cm above the last, and one vertex per joint fully on it.
std::vector<std::uint8_t> many_joints_glb(int joints) {
  GltfBuilder b;
  std::vector<float> pos, weights, ibm;
  std::vector<std::uint16_t> joint_ids;
  std::vector<std::string> nodes = {"{\"mesh\": 0, \"skin\": 0}"};
  for (int j = 0; j < joints; ++j) {
    pos.insert(pos.end(), {0.0f, 0.01f * static_cast<float>(j), 0.0f});
    joint_ids.insert(joint_ids.end(), {static_cast<std::uint16_t>(j), 0, 0, 0});
    weights.insert(weights.end(), {1, 0, 0, 0});
    ibm.insert(ibm.end(), {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -0.01f * static_cast<float>(j), 0, 1});
    nodes.push_back(fmt::format("{{\"translation\": [0, {}, 0]{}}}", j == 0 ? 0.0 : 0.01,
                                j + 1 < joints ? fmt::format(", \"children\": [{}]", j + 2) : ""));
  }
  const int p = b.floats(pos, "VEC3", true), jj = b.u16s(joint_ids, "VEC4"), w = b.floats(weights, "VEC4"),
            m = b.floats(ibm, "MAT4");
  std::vector<int> joint_nodes;
  for (int j = 0; j < joints; ++j) joint_nodes.push_back(j + 1);
  return b.glb(fmt::format(
      "\"scenes\": [{{\"nodes\": [0, 1]}}], \"nodes\": [{}], \"meshes\": [{{\"primitives\": [{{\"attributes\": "
      "{{\"POSITION\": {}, \"JOINTS_0\": {}, \"WEIGHTS_0\": {}}}, \"mode\": 0}}]}}], \"skins\": [{{\"joints\": [{}], "
      "\"inverseBindMatrices\": {}}}]",
      fmt::join(nodes, ", "), p, jj, w, fmt::join(joint_nodes, ", "), m));
}

TEST(AvatarLoader, MoreThan256JointsInOneSkin) {
  const AvatarModel m = load(many_joints_glb(300));
  ASSERT_EQ(m.skins.at(0).joints.size(), 300u);
  EXPECT_EQ(m.meshes[0].primitives[0].joint_sets[0][299].x, 299);
  const EvaluatedPose pose = evaluate_pose(m, {});
  ASSERT_EQ(pose.model_from_bind.at(0).size(), 300u);
  // Rest pose: every joint's model_from_bind is the identity (its IBM undoes its rest place).
  for (const glm::mat4& mat : pose.model_from_bind[0]) EXPECT_NEAR(mat[3].y, 0.0f, 1e-4f);
}

TEST(AvatarLoader, EightInfluencesKeptAndFoldedToFour) {
  GltfBuilder b;
  const int p = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", true);
  const int j0 = b.u8s({0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3}, "VEC4");
  const int w0 = b.floats({0.05f, 0.1f, 0.05f, 0.1f, 1, 0, 0, 0, 0.25f, 0.25f, 0.25f, 0.25f}, "VEC4");
  const int j1 = b.u8s({4, 5, 6, 7, 4, 5, 6, 7, 4, 5, 6, 7}, "VEC4");
  const int w1 = b.floats({0.3f, 0.2f, 0.1f, 0.1f, 0, 0, 0, 0, 0, 0, 0, 0}, "VEC4");
  std::string nodes = "{\"mesh\": 0, \"skin\": 0}";
  for (int k = 0; k < 8; ++k) nodes += ", {}";
  const AvatarModel m = load(b.glb(fmt::format(
      "\"nodes\": [{}], \"meshes\": [{{\"primitives\": [{{\"attributes\": {{\"POSITION\": {}, \"JOINTS_0\": {}, "
      "\"WEIGHTS_0\": {}, \"JOINTS_1\": {}, \"WEIGHTS_1\": {}}}}}]}}], \"skins\": [{{\"joints\": [1, 2, 3, 4, 5, 6, 7, 8]}}]",
      nodes, p, j0, w0, j1, w1)));
  const Primitive& prim = m.meshes[0].primitives[0];
  ASSERT_EQ(prim.joint_sets.size(), 2u);
  EXPECT_EQ(count_contents(m).max_influences, 8);
  const FourInfluences four = four_strongest_influences(prim);
  // Vertex 0: 0.3 (j4), 0.2 (j5), then 0.1 ties: j1 comes first in set order, then j3.
  EXPECT_EQ(four.joints[0], glm::u16vec4(4, 5, 1, 3));
  EXPECT_NEAR(four.weights[0].x, 0.3f / 0.7f, 1e-6f);
  EXPECT_NEAR(four.weights[0].x + four.weights[0].y + four.weights[0].z + four.weights[0].w, 1.0f, 1e-6f);
  EXPECT_EQ(four.joints[1].x, 0);
  EXPECT_FLOAT_EQ(four.weights[1].x, 1.0f);
}

TEST(AvatarLoader, MorphTargetsPaddedAcrossPrimitives) {
  GltfBuilder b;
  const int p = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", true);
  const int t = b.floats({0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3", true);
  const AvatarModel m = load(b.glb(fmt::format(
      "\"nodes\": [{{\"mesh\": 0}}], \"meshes\": [{{\"primitives\": ["
      "{{\"attributes\": {{\"POSITION\": {0}}}, \"targets\": [{{\"POSITION\": {1}}}, {{\"POSITION\": {1}}}]}},"
      "{{\"attributes\": {{\"POSITION\": {0}}}, \"targets\": [{{\"POSITION\": {1}}}]}}]}}]",
      p, t)));
  EXPECT_EQ(m.meshes[0].morph_target_count, 2);
  EXPECT_EQ(m.meshes[0].primitives[1].morph_targets.size(), 2u);
  EXPECT_TRUE(m.meshes[0].primitives[1].morph_targets[1].position_deltas_m.empty());
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_NE(m.warnings[0].find("different numbers of morph targets"), std::string::npos);
}

TEST(AvatarLoader, SparseAccessorReplacesElements) {
  GltfBuilder b;
  const int p = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", true);
  const int base = b.floats({0, 0, 0, 0, 0, 0, 0, 0, 0}, "VEC3");
  const int idx = b.u16s({2, 0}, "SCALAR");  // bufferView = idx (one view per accessor)
  const int val = b.floats({0, 0, 0.5f, 0, 0, 0}, "VEC3");
  std::string members = fmt::format(
      "\"nodes\": [{{\"mesh\": 0}}], \"meshes\": [{{\"primitives\": [{{\"attributes\": {{\"POSITION\": {}}}, "
      "\"targets\": [{{\"POSITION\": {}}}]}}]}}]",
      p, b.floats({0, 0, 0}, "SCALAR"));
  // The last accessor (a placeholder) becomes a sparse one over `base`'s view.
  std::string gltf = b.gltf_text(members);
  const std::string last = fmt::format("{{\"bufferView\": {}, \"componentType\": 5126, \"count\": 3, \"type\": \"SCALAR\"}}", 4);
  const std::string sparse = fmt::format(
      "{{\"bufferView\": {}, \"componentType\": 5126, \"count\": 3, \"type\": \"VEC3\", \"sparse\": {{\"count\": 2, "
      "\"indices\": {{\"bufferView\": {}, \"componentType\": 5123}}, \"values\": {{\"bufferView\": {}}}}}}}",
      base, idx, val);
  ASSERT_NE(gltf.find(last), std::string::npos);
  gltf.replace(gltf.find(last), last.size(), sparse);
  const AvatarModel m = load_avatar_from_memory(std::vector<std::uint8_t>(gltf.begin(), gltf.end()), "sparse.gltf");
  const auto& deltas = m.meshes[0].primitives[0].morph_targets[0].position_deltas_m;
  ASSERT_EQ(deltas.size(), 3u);
  EXPECT_EQ(deltas[2], glm::vec3(0.0f, 0.0f, 0.5f));  // sparse index 2 ← first value
  EXPECT_EQ(deltas[0], glm::vec3(0.0f));              // sparse index 0 ← second value (zeros)
  EXPECT_EQ(deltas[1], glm::vec3(0.0f));
}

// One triangle with TEXCOORD_0 and _1, its material's base colour texture carrying this
// KHR_texture_transform object.
std::string one_textured_triangle(const std::string& transform) {
  GltfBuilder b;
  const int p = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", true);
  const int uv0 = b.floats({0, 0, 1, 0, 0, 1}, "VEC2");
  const int uv1 = b.floats({0, 0, 0.5f, 0, 0, 0.5f}, "VEC2");
  return b.gltf_text(fmt::format(
      "\"extensionsUsed\": [\"KHR_texture_transform\"], \"nodes\": [{{\"mesh\": 0}}], "
      "\"meshes\": [{{\"primitives\": [{{\"attributes\": {{\"POSITION\": {}, \"TEXCOORD_0\": {}, \"TEXCOORD_1\": {}}}, "
      "\"material\": 0}}]}}], \"textures\": [{{}}], "
      "\"materials\": [{{\"pbrMetallicRoughness\": {{\"baseColorTexture\": {{\"index\": 0, "
      "\"extensions\": {{\"KHR_texture_transform\": {}}}}}}}}}]",
      p, uv0, uv1, transform));
}

TEST(AvatarLoader, TextureTransformsAndTheSecondUvSetAreRead) {
  const std::string text = one_textured_triangle(R"({"offset": [0.5, 0.25], "rotation": 1.5, "scale": [2, 3], "texCoord": 1})");
  const AvatarModel m = load_avatar_from_memory(std::vector<std::uint8_t>(text.begin(), text.end()), "transformed.gltf");
  const TextureRef& ref = m.materials.at(0).base_color_texture;
  EXPECT_EQ(ref.texture, 0);
  EXPECT_EQ(ref.uv_set, 1) << "KHR_texture_transform's texCoord overrides the textureInfo's";
  EXPECT_EQ(ref.offset, glm::vec2(0.5f, 0.25f));
  EXPECT_FLOAT_EQ(ref.rotation_rad, 1.5f);
  EXPECT_EQ(ref.uv_scale, glm::vec2(2.0f, 3.0f));
  EXPECT_EQ(m.meshes[0].primitives[0].uv1.at(1), glm::vec2(0.5f, 0.0f));
}

TEST(AvatarLoader, ABadTextureTransformIsRefusedNamingItsField) {
  const std::string text = one_textured_triangle(R"({"offset": "far"})");
  try {
    load_avatar_from_memory(std::vector<std::uint8_t>(text.begin(), text.end()), "bad_transform.gltf");
    FAIL() << "accepted";
  } catch (const AvatarError& e) {
    EXPECT_NE(std::string(e.what()).find("KHR_texture_transform.offset"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mesen::avatar
