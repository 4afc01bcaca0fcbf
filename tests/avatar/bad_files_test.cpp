// Damaged files made on purpose: each gives one AvatarError that names the file and the problem.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "gltf_builder.hpp"
#include "mesen/avatar/load.hpp"
#include "test_files.hpp"

namespace mesen::avatar {
namespace {

using namespace test;

std::string error_of(const std::vector<std::uint8_t>& bytes, const std::string& name = "bad.glb",
                     const LoadOptions& options = {}) {
  try {
    load_avatar_from_memory(bytes, name, options);
  } catch (const AvatarError& e) {
    return e.what();
  }
  return "(loaded)";
}

std::vector<std::uint8_t> bytes_of(const std::string& s) { return {s.begin(), s.end()}; }

#define EXPECT_CONTAINS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

TEST(AvatarBadFiles, TruncatedGlbNamesTheFile) {
  std::vector<std::uint8_t> glb = plain_glb();
  glb.resize(glb.size() / 2);
  const std::string e = error_of(glb, "cut.glb");
  EXPECT_CONTAINS(e, "avatar file 'cut.glb': ");
  EXPECT_CONTAINS(e, "truncated");
}

// A picture, an archive, a recording or text given as an avatar is named for what it is, not fed
// to the JSON parser (whose message would quote a binary byte).
TEST(AvatarBadFiles, OtherKindsOfFileAreNamed) {
  const auto kind_error = [](const std::string& magic) {
    std::string bytes = magic;
    bytes.resize(64, '\x01');
    return error_of(bytes_of(bytes), "given.vrm");
  };
  EXPECT_CONTAINS(kind_error("\x89PNG\r\n\x1a\n"), "avatar file 'given.vrm': is a PNG image, not a glTF or VRM file");
  EXPECT_CONTAINS(kind_error("\xff\xd8\xff\xe0"), "is a JPEG image, not a glTF or VRM file");
  EXPECT_CONTAINS(kind_error(std::string("PK\x03\x04", 4)), "is a ZIP archive");
  EXPECT_CONTAINS(kind_error("fLaC"), "is a FLAC recording");
  EXPECT_CONTAINS(error_of(bytes_of("# My avatar\nA README, not a model.\n"), "notes.gltf"), "is plain text");
  EXPECT_CONTAINS(kind_error(std::string("\x00\x01\x02", 3)), "is a binary file of an unknown kind");
  // JSON that is not glTF still reaches the parser and gets its message.
  EXPECT_EQ(error_of(bytes_of("{\"asset\": 1}"), "j.gltf").find("not a glTF or VRM file"), std::string::npos);
}

TEST(AvatarBadFiles, EmptyAndNotGltf) {
  EXPECT_CONTAINS(error_of({}, "empty.vrm"), "avatar file 'empty.vrm': the file is empty");
  EXPECT_CONTAINS(error_of(bytes_of("hello"), "text.gltf"), "avatar file 'text.gltf': ");
  EXPECT_CONTAINS(error_of(bytes_of("[1, 2]"), "array.gltf"), "avatar file 'array.gltf': ");
}

TEST(AvatarBadFiles, MissingFileAndFolder) {
  try {
    load_avatar("/nonexistent/host.vrm");
    FAIL();
  } catch (const AvatarError& e) {
    EXPECT_STREQ(e.what(), "avatar file '/nonexistent/host.vrm': cannot open it (missing or unreadable)");
  }
  EXPECT_THROW(load_avatar("/tmp"), AvatarError);
}

// The strip with one JSON fragment replaced.
std::vector<std::uint8_t> strip_with(const std::string& from, const std::string& to) {
  GltfBuilder b;
  TestAvatar a = make_test_avatar(b);
  std::string text = b.gltf_text(a.members);
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::runtime_error("fragment not found: " + from);
  text.replace(at, from.size(), to);
  return bytes_of(text);
}

TEST(AvatarBadFiles, AccessorPastItsBuffer) {
  const std::string e = error_of(strip_with("\"count\": 6, \"type\": \"VEC3\"", "\"count\": 600, \"type\": \"VEC3\""), "long.gltf");
  EXPECT_CONTAINS(e, "avatar file 'long.gltf': mesh 0 'Strip' primitive 0 POSITION: accessor 0 (600 elements from byte 0) "
                     "reads past the end of bufferView 0");
}

TEST(AvatarBadFiles, BufferViewPastItsBuffer) {
  const std::string e = error_of(strip_with("\"byteOffset\": 0, \"byteLength\": 72", "\"byteOffset\": 0, \"byteLength\": 7200"));
  EXPECT_CONTAINS(e, "bufferView 0 (bytes 0+7200) reads past the end of buffer 0");
}

TEST(AvatarBadFiles, IndexPastTheVertices) {
  // Index accessor 1 holds u16 indices; point it at the joints' bytes (values up to 1) — fine —
  // so instead give the primitive the POSITION of a 3-vertex accessor: indices reach 5.
  GltfBuilder b;
  const int p = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", true);
  const int i = b.u16s({0, 1, 5}, "SCALAR");
  const std::string e = error_of(b.glb(fmt::format(
      "\"nodes\": [{{\"mesh\": 0}}], \"meshes\": [{{\"primitives\": [{{\"attributes\": {{\"POSITION\": {}}}, \"indices\": {}}}]}}]",
      p, i)));
  EXPECT_CONTAINS(e, "mesh 0 primitive 0 index 2 is 5, past its 3 vertices");
}

TEST(AvatarBadFiles, JointPastTheSkin) {
  const std::string e = error_of(strip_with("\"joints\": [1, 2]", "\"joints\": [1]"));
  EXPECT_CONTAINS(e, "uses joint 1, but skin 0 (on node 0) has 1 joints");
}

TEST(AvatarBadFiles, AbsurdCountIsRefusedBeforeAllocating) {
  // An accessor without a bufferView is zeros: only the count says how big it is.
  const std::string e = error_of(strip_with("\"accessors\": [", "\"accessors\": [{\"componentType\": 5126, \"count\": 4000000000000, \"type\": \"MAT4\"},"));
  // Accessor indices shift by one, so POSITION is now this absurd one.
  EXPECT_CONTAINS(e, "absurd");
}

TEST(AvatarBadFiles, DeepJsonIsRefused) {
  std::string deep = "{\"asset\": {\"version\": \"2.0\"}, \"extras\": ";
  for (int i = 0; i < 100000; ++i) deep += '[';
  const std::string e = error_of(bytes_of(deep), "deep.gltf");
  EXPECT_CONTAINS(e, "avatar file 'deep.gltf': its JSON nests 100001 levels deep");
}

TEST(AvatarBadFiles, WrongCoreJsonType) {
  const std::string e = error_of(strip_with("\"skin\": 0", "\"skin\": \"zero\""));
  EXPECT_CONTAINS(e, "glTF JSON: nodes[0].skin is a string, expected an index");
}

TEST(AvatarBadFiles, NodeCycleAndTwoParents) {
  EXPECT_CONTAINS(error_of(strip_with("\"children\": [3, 12, 15]", "\"children\": [3, 12, 15, 1]")), "form a cycle");
  EXPECT_CONTAINS(error_of(strip_with("\"children\": [3, 12, 15]", "\"children\": [3, 12, 15, 4]")),
                  "node 4 has two parents (nodes 2 and 3");
  EXPECT_CONTAINS(error_of(strip_with("\"scenes\": [{\"nodes\": [0, 1]}]", "\"scenes\": [{\"nodes\": [0, 1, 40]}]")),
                  "scene 0 names node 40, which does not exist");
}

TEST(AvatarBadFiles, ExternalFilesRefusedInMemory) {
  GltfBuilder b;
  const TestAvatar a = make_test_avatar(b);
  const std::string e = error_of(bytes_of(b.json(a.members, "strip.bin")), "mem.gltf");
  EXPECT_CONTAINS(e, "avatar file 'mem.gltf': ");
  EXPECT_CONTAINS(e, "strip.bin");
}

TEST(AvatarBadFiles, ExternalFilesOutsideTheFolderRefused) {
  GltfBuilder b;
  const TestAvatar a = make_test_avatar(b);
  write_temp_file("outside.bin", std::string(300, '\0'));
  const std::string text = b.json(a.members, "../outside.bin");
  const std::string file = write_temp_file("inner/escape.gltf", text);
  try {
    load_avatar(file);
    FAIL();
  } catch (const AvatarError& e) {
    EXPECT_CONTAINS(std::string(e.what()), "outside the avatar's folder");
  }
}

TEST(AvatarBadFiles, ExternalBufferBesideTheFileLoads) {
  GltfBuilder b;
  const TestAvatar a = make_test_avatar(b);
  const std::vector<std::uint8_t> glb = b.glb(a.members);
  // The GLB's BIN chunk is the buffer: write it beside a .gltf that names it.
  const std::uint32_t json_len = glb[12] | glb[13] << 8 | glb[14] << 16 | std::uint32_t(glb[15]) << 24;
  write_temp_file("beside/strip.bin", std::vector<std::uint8_t>(glb.begin() + 28 + json_len, glb.end()));
  const std::string file = write_temp_file("beside/strip.gltf", b.json(a.members, "strip.bin"));
  EXPECT_EQ(load_avatar(file).meshes.at(0).primitives.at(0).positions_m.size(), 6u);
}

TEST(AvatarBadFiles, RequiredExtensionNotRead) {
  const std::string e = error_of(strip_with("\"scene\": 0", "\"extensionsRequired\": [\"EXT_meshopt_compression\"], \"scene\": 0"));
  EXPECT_CONTAINS(e, "requires glTF extension EXT_meshopt_compression");
}

TEST(AvatarBadFiles, BrokenImageIsAWarning) {
  GltfBuilder b;
  const TestAvatar a = make_test_avatar(b);
  const int junk = b.u8s({1, 2, 3, 4, 5, 6, 7, 8}, "SCALAR");
  const AvatarModel m = load_avatar_from_memory(
      b.glb(a.members + fmt::format(", \"images\": [{{\"bufferView\": {}, \"mimeType\": \"image/png\"}}], "
                                    "\"textures\": [{{\"source\": 0}}]",
                                    junk)),
      "img.glb");
  ASSERT_EQ(m.images.size(), 1u);
  EXPECT_TRUE(m.images[0].rgba8.empty());
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_CONTAINS(m.warnings[0], "image 0 cannot be decoded");
}

}  // namespace
}  // namespace mesen::avatar
