// The loader on thousands of seeded mutations of valid files (truncations, flipped bytes,
// changed numbers in the JSON, cut or repeated slices): each either loads into a model whose
// indices all hold, or fails with an AvatarError. Never another exception, never a crash (run
// under ASan/UBSan in the debug preset). The libFuzzer target (fuzz/) explores further.
#include <filesystem>
#include <fstream>
#include <random>

#include <gtest/gtest.h>

#include "mesen/avatar/load.hpp"
#include "mesen/avatar/pose.hpp"
#include "test_files.hpp"

namespace mesen::avatar {
namespace {

using Bytes = std::vector<std::uint8_t>;

bool is_glb(const Bytes& b) { return b.size() >= 20 && b[0] == 'g' && b[1] == 'l' && b[2] == 'T' && b[3] == 'F'; }

std::uint32_t u32_at(const Bytes& b, std::size_t at) {
  return b[at] | b[at + 1] << 8 | b[at + 2] << 16 | std::uint32_t(b[at + 3]) << 24;
}
void put_u32(Bytes& b, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b[at + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(v >> (8 * i));
}

// A GLB with its JSON chunk replaced and the lengths fixed, so mutations reach past the header.
Bytes rewrap_glb(const Bytes& glb, const Bytes& json) {
  const std::uint32_t json_len = u32_at(glb, 12);
  Bytes padded = json;
  while (padded.size() % 4) padded.push_back(' ');
  Bytes out(20 + padded.size() + (glb.size() - 20 - json_len));
  std::copy(glb.begin(), glb.begin() + 20, out.begin());
  std::copy(padded.begin(), padded.end(), out.begin() + 20);
  std::copy(glb.begin() + 20 + json_len, glb.end(), out.begin() + 20 + static_cast<std::ptrdiff_t>(padded.size()));
  put_u32(out, 8, static_cast<std::uint32_t>(out.size()));
  put_u32(out, 12, static_cast<std::uint32_t>(padded.size()));
  return out;
}

Bytes json_of(const Bytes& file) {
  if (!is_glb(file)) return file;
  return Bytes(file.begin() + 20, file.begin() + 20 + u32_at(file, 12));
}

Bytes mutate(const Bytes& original, std::mt19937& rng) {
  auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
  Bytes json = json_of(original);
  const int kind = static_cast<int>(pick(6));
  if (kind == 0) {  // truncate anywhere
    Bytes b = original;
    b.resize(pick(b.size()));
    return b;
  }
  if (kind == 1) {  // flip bytes anywhere
    Bytes b = original;
    for (std::size_t k = 0, n = 1 + pick(8); k < n; ++k) b[pick(b.size())] ^= static_cast<std::uint8_t>(1u << pick(8));
    return b;
  }
  if (kind == 2) {  // a number in the JSON becomes another
    static const char* kNumbers[] = {"0", "1", "2", "3", "4", "6", "255", "256", "65535", "-1", "4294967295",
                                     "18446744073709551615", "1e9", "99999999999", "3.5", "-0.0", "1e308"};
    for (int tries = 0; tries < 20; ++tries) {
      const std::size_t at = pick(json.size());
      if (!std::isdigit(json[at])) continue;
      std::size_t b = at, e = at;
      while (b > 0 && std::isdigit(json[b - 1])) --b;
      while (e < json.size() && std::isdigit(json[e])) ++e;
      const std::string n = kNumbers[pick(std::size(kNumbers))];
      json.erase(json.begin() + static_cast<std::ptrdiff_t>(b), json.begin() + static_cast<std::ptrdiff_t>(e));
      json.insert(json.begin() + static_cast<std::ptrdiff_t>(b), n.begin(), n.end());
      break;
    }
  } else if (kind == 3) {  // cut a slice of the JSON
    const std::size_t at = pick(json.size()), n = std::min(json.size() - at, 1 + pick(40));
    json.erase(json.begin() + static_cast<std::ptrdiff_t>(at), json.begin() + static_cast<std::ptrdiff_t>(at + n));
  } else if (kind == 4) {  // repeat a slice of the JSON
    const std::size_t at = pick(json.size()), n = std::min(json.size() - at, 1 + pick(60));
    const Bytes slice(json.begin() + static_cast<std::ptrdiff_t>(at), json.begin() + static_cast<std::ptrdiff_t>(at + n));
    json.insert(json.begin() + static_cast<std::ptrdiff_t>(pick(json.size())), slice.begin(), slice.end());
  } else {  // swap structure: brackets, quotes, colons
    static const char kTokens[] = "[]{}\":,0 \"";
    for (std::size_t k = 0, n = 1 + pick(3); k < n; ++k) json[pick(json.size())] = static_cast<std::uint8_t>(kTokens[pick(10)]);
  }
  return is_glb(original) ? rewrap_glb(original, json) : json;
}

// What a loaded model promises its users (model.hpp): every index is in range.
void expect_consistent(const AvatarModel& m) {
  const auto n_nodes = m.nodes.size();
  ASSERT_EQ(m.node_order.size(), n_nodes);
  for (const Node& node : m.nodes) {
    ASSERT_LT(node.parent, static_cast<int>(n_nodes));
    ASSERT_LT(node.mesh, static_cast<int>(m.meshes.size()));
    ASSERT_LT(node.skin, static_cast<int>(m.skins.size()));
    if (node.mesh >= 0) {
      ASSERT_EQ(node.morph_weights.size(), static_cast<std::size_t>(m.meshes[static_cast<std::size_t>(node.mesh)].morph_target_count));
    }
  }
  for (const Mesh& mesh : m.meshes)
    for (const Primitive& p : mesh.primitives) {
      for (const std::uint32_t i : p.indices) ASSERT_LT(i, p.positions_m.size());
      ASSERT_LT(p.material, static_cast<int>(m.materials.size()));
      ASSERT_EQ(p.morph_targets.size(), static_cast<std::size_t>(mesh.morph_target_count));
    }
  for (const Skin& s : m.skins) {
    ASSERT_EQ(s.joint_from_bind.size(), s.joints.size());
    for (const int j : s.joints) ASSERT_LT(static_cast<std::size_t>(j), n_nodes);
  }
  for (const Texture& t : m.textures) ASSERT_LT(t.image, static_cast<int>(m.images.size()));
  for (const int node : m.humanoid.node_of_bone) ASSERT_LT(node, static_cast<int>(n_nodes));
}

void exercise(const AvatarModel& m) {
  AvatarPose pose;
  for (const Expression& e : m.expressions) pose.expression_weights[e.name] = 1.0f;
  pose.look = LookAngles{25.0f, -10.0f};
  for (int b = 0; b < kHumanoidBoneCount; ++b) pose.bone_rotations[static_cast<std::size_t>(b)] = glm::angleAxis(0.3f, glm::vec3(0, 1, 0));
  evaluate_pose(m, pose);
  for (const Mesh& mesh : m.meshes)
    for (const Primitive& p : mesh.primitives) four_strongest_influences(p);
}

Bytes read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), {});
}

TEST(AvatarMutations, EveryMutationLoadsOrFailsCleanly) {
  std::vector<std::pair<std::string, Bytes>> seeds = {
      {"vrm1.glb", test::vrm1_glb()}, {"vrm0.glb", test::vrm0_glb()}, {"plain.glb", test::plain_glb()}};
  const std::string assimp = MESEN_ASSIMP_GLTF2_DIR;
  for (const char* f : {"/BoxTextured-glTF-Binary/BoxTextured.glb", "/BoxTextured-glTF-Embedded/BoxTextured.gltf",
                        "/simple_skin/simple_skin.gltf"})
    if (std::filesystem::exists(assimp + f)) seeds.emplace_back(f, read(assimp + f));

  std::mt19937 rng(20240611);
  int loaded = 0, refused = 0;
  for (const auto& [name, original] : seeds) {
    for (int k = 0; k < 1500; ++k) {
      const Bytes bytes = mutate(original, rng);
      LoadOptions options;
      options.decode_images = k % 4 == 0;
      try {
        const AvatarModel m = load_avatar_from_memory(bytes, name, options);
        expect_consistent(m);
        exercise(m);
        ++loaded;
      } catch (const AvatarError& e) {
        ASSERT_EQ(std::string(e.what()).rfind("avatar file '" + name + "': ", 0), 0u) << e.what();
        ++refused;
      } catch (const std::exception& e) {
        FAIL() << name << " mutation " << k << " threw a " << typeid(e).name() << ": " << e.what();
      }
      if (HasFatalFailure()) return;
    }
  }
  EXPECT_GT(loaded, 500);   // the mutations do not all break the file …
  EXPECT_GT(refused, 500);  // … nor all leave it intact
  RecordProperty("loaded", loaded);
  RecordProperty("refused", refused);
}

}  // namespace
}  // namespace mesen::avatar
