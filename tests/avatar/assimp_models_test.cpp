// Debian's assimp-testmodels: every broken glTF2 file gives a clear error naming the file and
// the problem, and the valid samples load (skipped where the package is not installed).
#include <filesystem>

#include <gtest/gtest.h>

#include "mesen/avatar/load.hpp"
#include "mesen/avatar/pose.hpp"

namespace mesen::avatar {
namespace {

const std::string kDir = MESEN_ASSIMP_GLTF2_DIR;

struct Broken {
  const char* file;
  const char* problem;  // part of the message
};

class AssimpBrokenFile : public testing::TestWithParam<Broken> {};

TEST_P(AssimpBrokenFile, GivesAClearError) {
  const std::string path = kDir + "/" + GetParam().file;
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "assimp-testmodels not installed";
  try {
    load_avatar(path);
    FAIL() << path << " loaded";
  } catch (const AvatarError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("avatar file '" + path + "': ", 0), 0u) << what;
    EXPECT_NE(what.find(GetParam().problem), std::string::npos) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Glb2, AssimpBrokenFile,
    testing::Values(
        Broken{"wrongTypes/badArray.gltf", "meshes[0].primitives is an object, expected an array"},
        Broken{"wrongTypes/badExtension.gltf", "KHR_texture_transform is a string, expected an object"},
        Broken{"wrongTypes/badNumber.gltf", "materials[0].normalTexture.scale is a string, expected a number"},
        Broken{"wrongTypes/badObject.gltf", "materials[0].pbrMetallicRoughness is an array, expected an object"},
        Broken{"wrongTypes/badString.gltf", "scenes[0].name is a number, expected a string"},
        Broken{"wrongTypes/badUint.gltf", "baseColorTexture.index is a negative number, expected an index"},
        Broken{"IndexOutOfRange/IndexOutOfRange.gltf", "index 0 is 255, past its 24 vertices"},
        Broken{"IndexOutOfRange/AllIndicesOutOfRange.gltf", "index 0 is 65535, past its 24 vertices"},
        Broken{"MissingBin/BoxTextured.gltf", "BoxTextured0.bin"},
        Broken{"RecursiveNodes/RecursiveNodes.gltf", "form a cycle"},
        Broken{"SchemaFailures/sceneWrongType.gltf", "BoxTextured0.bin"},
        Broken{"draco/2CylinderEngine.gltf", "bufferView"},
        Broken{"BoxTextured-glTF-techniqueWebGL/BoxTextured.gltf", "requires glTF extension KHR_technique_webgl"}),
    [](const testing::TestParamInfo<Broken>& param_info) {
      std::string name;
      for (const char c : std::string(param_info.param.file)) name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
      return name;
    });

TEST(AssimpValidFiles, EveryOtherGltf2SampleLoads) {
  if (!std::filesystem::exists(kDir)) GTEST_SKIP() << "assimp-testmodels not installed";
  const std::vector<std::string> broken = {"wrongTypes", "IndexOutOfRange", "MissingBin", "RecursiveNodes",
                                           "SchemaFailures", "draco", "techniqueWebGL"};
  int loaded = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(kDir)) {
    const std::string path = entry.path().string();
    const std::string ext = entry.path().extension().string();
    if (ext != ".gltf" && ext != ".glb") continue;
    if (std::any_of(broken.begin(), broken.end(), [&](const std::string& b) { return path.find(b) != std::string::npos; }))
      continue;
    SCOPED_TRACE(path);
    const AvatarModel m = load_avatar(path);
    evaluate_pose(m, {});  // and every index it holds is safe to use
    ++loaded;
  }
  EXPECT_GE(loaded, 30);
}

TEST(AssimpValidFiles, SimpleSkinAndMorphCube) {
  if (!std::filesystem::exists(kDir)) GTEST_SKIP() << "assimp-testmodels not installed";
  const AvatarModel skin = load_avatar(kDir + "/simple_skin/simple_skin.gltf");
  ASSERT_EQ(skin.skins.size(), 1u);
  EXPECT_EQ(skin.skins[0].joints.size(), 2u);
  EXPECT_EQ(skin.meshes.at(0).primitives.at(0).positions_m.size(), 10u);
  const AvatarModel cube = load_avatar(kDir + "/glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf");
  EXPECT_EQ(cube.meshes.at(0).morph_target_count, 2);
  const AvatarModel boxed = load_avatar(kDir + "/BoxTextured-glTF-Binary/BoxTextured.glb");
  ASSERT_EQ(boxed.images.size(), 1u);
  EXPECT_EQ(boxed.images[0].rgba8.size(), static_cast<std::size_t>(boxed.images[0].width * boxed.images[0].height * 4));
  EXPECT_GT(boxed.images[0].width, 0);
}

TEST(AssimpValidFiles, KhronosTextureTransformTestReadsEachTransform) {
  // glTF-Sample-Models' TextureTransformTest: one material per transform on the base colour.
  const std::string path = kDir + "/textureTransform/TextureTransformTest.gltf";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "assimp-testmodels not installed";
  const AvatarModel m = load_avatar(path);
  const auto by_name = [&](const std::string& name) -> const TextureRef& {
    for (const Material& mat : m.materials)
      if (mat.name == name) return mat.base_color_texture;
    ADD_FAILURE() << "no material " << name;
    return m.materials.at(0).base_color_texture;
  };
  EXPECT_EQ(by_name("Offset U").offset, glm::vec2(0.5f, 0.0f));
  EXPECT_EQ(by_name("Offset V").offset, glm::vec2(0.0f, 0.5f));
  EXPECT_FLOAT_EQ(by_name("Rotation").rotation_rad, 0.39269908f);
  EXPECT_EQ(by_name("Scale").uv_scale, glm::vec2(1.5f, 1.5f));
  const TextureRef& all = by_name("All");
  EXPECT_EQ(all.offset, glm::vec2(-0.2f, -0.1f));
  EXPECT_FLOAT_EQ(all.rotation_rad, 0.3f);
  EXPECT_EQ(all.uv_scale, glm::vec2(1.5f, 1.5f));
  EXPECT_EQ(by_name("Correct").offset, glm::vec2(0.0f)) << "no transform: identity";
  EXPECT_EQ(by_name("Correct").uv_scale, glm::vec2(1.0f));
}

}  // namespace
}  // namespace mesen::avatar
