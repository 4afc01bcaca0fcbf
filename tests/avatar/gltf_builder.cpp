// GltfBuilder and the test avatar (see gltf_builder.hpp).
#include "gltf_builder.hpp"

#include <cstring>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

namespace mesen::avatar::test {
namespace {

std::string base64(const std::vector<std::uint8_t>& in) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = unsigned(in[i]) << 16 | unsigned(in[i + 1]) << 8 | in[i + 2];
    out += {k[v >> 18], k[(v >> 12) & 63], k[(v >> 6) & 63], k[v & 63]};
  }
  if (i + 1 == in.size()) {
    const unsigned v = unsigned(in[i]) << 16;
    out += {k[v >> 18], k[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == in.size()) {
    const unsigned v = unsigned(in[i]) << 16 | unsigned(in[i + 1]) << 8;
    out += {k[v >> 18], k[(v >> 12) & 63], k[(v >> 6) & 63], '='};
  }
  return out;
}

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

int components(const std::string& type) {
  if (type == "SCALAR") return 1;
  if (type == "VEC2") return 2;
  if (type == "VEC3") return 3;
  if (type == "VEC4") return 4;
  return 16;  // MAT4
}

}  // namespace

int GltfBuilder::add(const void* data, std::size_t bytes, int component_type, std::size_t count,
                     const std::string& type, const std::string& min_max) {
  while (bin_.size() % 4 != 0) bin_.push_back(0);
  const std::size_t offset = bin_.size();
  bin_.resize(offset + bytes);
  std::memcpy(bin_.data() + offset, data, bytes);
  views_.push_back(fmt::format("{{\"buffer\": 0, \"byteOffset\": {}, \"byteLength\": {}}}", offset, bytes));
  accessors_.push_back(fmt::format("{{\"bufferView\": {}, \"componentType\": {}, \"count\": {}, \"type\": \"{}\"{}}}",
                                   views_.size() - 1, component_type, count, type, min_max));
  return static_cast<int>(accessors_.size()) - 1;
}

int GltfBuilder::floats(const std::vector<float>& v, const std::string& type, bool min_max) {
  const auto n = static_cast<std::size_t>(components(type));
  std::string mm;
  if (min_max) {  // POSITION must have min and max (glTF 2.0 §3.7.2.1)
    std::vector<float> lo(n, 1e30f), hi(n, -1e30f);
    for (std::size_t i = 0; i < v.size(); ++i) {
      lo[i % n] = std::min(lo[i % n], v[i]);
      hi[i % n] = std::max(hi[i % n], v[i]);
    }
    mm = fmt::format(", \"min\": [{}], \"max\": [{}]", fmt::join(lo, ", "), fmt::join(hi, ", "));
  }
  return add(v.data(), v.size() * 4, 5126, v.size() / n, type, mm);
}
int GltfBuilder::u16s(const std::vector<std::uint16_t>& v, const std::string& type) {
  return add(v.data(), v.size() * 2, 5123, v.size() / static_cast<std::size_t>(components(type)), type, "");
}
int GltfBuilder::u8s(const std::vector<std::uint8_t>& v, const std::string& type) {
  return add(v.data(), v.size(), 5121, v.size() / static_cast<std::size_t>(components(type)), type, "");
}
int GltfBuilder::u32s(const std::vector<std::uint32_t>& v, const std::string& type) {
  return add(v.data(), v.size() * 4, 5125, v.size() / static_cast<std::size_t>(components(type)), type, "");
}

std::string GltfBuilder::json(const std::string& members, const std::string& buffer_uri) const {
  std::vector<std::uint8_t> padded = bin_;
  while (padded.size() % 4 != 0) padded.push_back(0);
  return fmt::format(
      "{{\"asset\": {{\"version\": \"2.0\", \"generator\": \"mesen tests\"}},\n"
      "\"buffers\": [{{\"byteLength\": {}{}}}],\n\"bufferViews\": [{}],\n\"accessors\": [{}]{}{}}}",
      padded.size(), buffer_uri.empty() ? "" : ", \"uri\": \"" + buffer_uri + "\"", fmt::join(views_, ",\n"),
      fmt::join(accessors_, ",\n"), members.empty() ? "" : ",\n", members);
}

std::string GltfBuilder::gltf_text(const std::string& members) const {
  std::vector<std::uint8_t> padded = bin_;
  while (padded.size() % 4 != 0) padded.push_back(0);
  return json(members, "data:application/octet-stream;base64," + base64(padded));
}

std::vector<std::uint8_t> GltfBuilder::glb(const std::string& members) const {
  std::string text = json(members, "");
  while (text.size() % 4 != 0) text += ' ';
  std::vector<std::uint8_t> bin = bin_;
  while (bin.size() % 4 != 0) bin.push_back(0);
  std::vector<std::uint8_t> out;
  put_u32(out, 0x46546C67);  // "glTF"
  put_u32(out, 2);
  put_u32(out, static_cast<std::uint32_t>(12 + 8 + text.size() + 8 + bin.size()));
  put_u32(out, static_cast<std::uint32_t>(text.size()));
  put_u32(out, 0x4E4F534A);  // JSON
  out.insert(out.end(), text.begin(), text.end());
  put_u32(out, static_cast<std::uint32_t>(bin.size()));
  put_u32(out, 0x004E4942);  // BIN
  out.insert(out.end(), bin.begin(), bin.end());
  return out;
}

TestAvatar make_test_avatar(GltfBuilder& b, bool facing_minus_z, bool second_instance, bool eyes) {
  const float s = facing_minus_z ? -1.0f : 1.0f;  // VRM 0.x: the avatar's left is −X, its front −Z
  // A strip from y = 1.0 (hips) to 1.2 (above spine at 1.1), two vertices a row.
  const int pos = b.floats({-0.1f, 1.0f, 0, 0.1f, 1.0f, 0, -0.1f, 1.1f, 0, 0.1f, 1.1f, 0, -0.1f, 1.2f, 0, 0.1f, 1.2f, 0},
                           "VEC3", true);
  const int idx = b.u16s({0, 1, 2, 1, 3, 2, 2, 3, 4, 3, 5, 4}, "SCALAR");
  const int joints = b.u8s({0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, "VEC4");
  const int weights = b.floats({1, 0, 0, 0, 1, 0, 0, 0, 0.5f, 0.5f, 0, 0, 0.5f, 0.5f, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, "VEC4");
  // Target 0 moves the top row forward 0.1 m; target 1 the middle row.
  const int t0 = b.floats({0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.1f * s, 0, 0, 0.1f * s}, "VEC3", true);
  const int t1 = b.floats({0, 0, 0, 0, 0, 0, 0, 0, 0.1f * s, 0, 0, 0.1f * s, 0, 0, 0, 0, 0, 0}, "VEC3", true);
  // Inverse bind matrices: hips at y = 1.0, spine at 1.1 (column-major translations).
  const int ibm = b.floats({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1.0f, 0, 1, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1.1f, 0, 1},
                           "MAT4");

  struct N {
    const char* name;
    float x, y, z;
    std::vector<int> children;
  };
  const std::vector<N> nodes = {
      {"Body", 0, 0, 0, {}},
      {"Hips", 0, 1.0f, 0, {kSpine, kLeftUpperLeg, kRightUpperLeg}},
      {"Spine", 0, 0.1f, 0, {kHead, kLeftUpperArm, kRightUpperArm}},
      {"Head", 0, 0.5f, 0, eyes ? std::vector<int>{kLeftEye, kRightEye} : std::vector<int>{}},
      {"LeftEye", 0.03f, 0.05f, 0.08f, {}},
      {"RightEye", -0.03f, 0.05f, 0.08f, {}},
      {"LeftUpperLeg", 0.1f, -0.05f, 0, {kLeftLowerLeg}},
      {"LeftLowerLeg", 0, -0.45f, 0, {kLeftFoot}},
      {"LeftFoot", 0, -0.45f, 0, {}},
      {"RightUpperLeg", -0.1f, -0.05f, 0, {kRightLowerLeg}},
      {"RightLowerLeg", 0, -0.45f, 0, {kRightFoot}},
      {"RightFoot", 0, -0.45f, 0, {}},
      {"LeftUpperArm", 0.2f, 0.4f, 0, {kLeftLowerArm}},
      {"LeftLowerArm", 0.25f, 0, 0, {kLeftHand}},
      {"LeftHand", 0.25f, 0, 0, {}},
      {"RightUpperArm", -0.2f, 0.4f, 0, {kRightLowerArm}},
      {"RightLowerArm", -0.25f, 0, 0, {kRightHand}},
      {"RightHand", -0.25f, 0, 0, {}},
  };
  std::vector<std::string> json_nodes;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const N& n = nodes[i];
    if (i == kBody) {
      json_nodes.push_back("{\"name\": \"Body\", \"mesh\": 0, \"skin\": 0}");
      continue;
    }
    if (!eyes && (i == kLeftEye || i == kRightEye)) {
      json_nodes.push_back(fmt::format("{{\"name\": \"Unused{}\"}}", i));
      continue;
    }
    json_nodes.push_back(fmt::format("{{\"name\": \"{}\", \"translation\": [{}, {}, {}]{}}}", n.name, n.x * s, n.y, n.z * s,
                                     n.children.empty() ? "" : fmt::format(", \"children\": [{}]", fmt::join(n.children, ", "))));
  }
  TestAvatar a;
  std::string roots = fmt::format("{}, {}", kBody, kHips);
  if (second_instance) {
    a.second_body_node = static_cast<int>(json_nodes.size());
    json_nodes.push_back("{\"name\": \"Body2\", \"mesh\": 0, \"skin\": 0}");
    roots += fmt::format(", {}", a.second_body_node);
  }
  if (!eyes) roots += fmt::format(", {}, {}", kLeftEye, kRightEye);
  a.members = fmt::format(
      "\"scene\": 0, \"scenes\": [{{\"nodes\": [{}]}}],\n\"nodes\": [{}],\n"
      "\"meshes\": [{{\"name\": \"Strip\", \"primitives\": [{{\"attributes\": {{\"POSITION\": {}, \"JOINTS_0\": {}, "
      "\"WEIGHTS_0\": {}}}, \"indices\": {}, \"material\": 0, \"targets\": [{{\"POSITION\": {}}}, {{\"POSITION\": {}}}]}}], "
      "\"extras\": {{\"targetNames\": [\"up\", \"mid\"]}}}}],\n"
      "\"skins\": [{{\"joints\": [{}, {}], \"inverseBindMatrices\": {}}}],\n"
      "\"materials\": [{{\"name\": \"Skin\", \"pbrMetallicRoughness\": {{\"baseColorFactor\": [1, 0.8, 0.7, 1]}}}}]",
      roots, fmt::join(json_nodes, ",\n"), pos, joints, weights, idx, t0, t1, kHips, kSpine, ibm);
  return a;
}

namespace {
const std::vector<std::pair<const char*, int>>& bones(bool eyes) {
  static const std::vector<std::pair<const char*, int>> with_eyes = {
      {"hips", kHips}, {"spine", kSpine}, {"head", kHead}, {"leftEye", kLeftEye}, {"rightEye", kRightEye},
      {"leftUpperLeg", kLeftUpperLeg}, {"leftLowerLeg", kLeftLowerLeg}, {"leftFoot", kLeftFoot},
      {"rightUpperLeg", kRightUpperLeg}, {"rightLowerLeg", kRightLowerLeg}, {"rightFoot", kRightFoot},
      {"leftUpperArm", kLeftUpperArm}, {"leftLowerArm", kLeftLowerArm}, {"leftHand", kLeftHand},
      {"rightUpperArm", kRightUpperArm}, {"rightLowerArm", kRightLowerArm}, {"rightHand", kRightHand}};
  static const std::vector<std::pair<const char*, int>> without = [] {
    std::vector<std::pair<const char*, int>> v;
    for (const auto& b : with_eyes)
      if (b.second != kLeftEye && b.second != kRightEye) v.push_back(b);
    return v;
  }();
  return eyes ? with_eyes : without;
}
}  // namespace

std::string vrm1_human_bones(bool eyes) {
  std::vector<std::string> out;
  for (const auto& [name, node] : bones(eyes)) out.push_back(fmt::format("\"{}\": {{\"node\": {}}}", name, node));
  return fmt::format("{}", fmt::join(out, ", "));
}

std::string vrm0_human_bones(bool eyes) {
  std::vector<std::string> out;
  for (const auto& [name, node] : bones(eyes)) out.push_back(fmt::format("{{\"bone\": \"{}\", \"node\": {}}}", name, node));
  return fmt::format("{}", fmt::join(out, ", "));
}

std::string write_temp_file(const std::string& name, const std::vector<std::uint8_t>& bytes) {
  const auto dir = std::filesystem::temp_directory_path() / "mesen_avatar_tests";
  const auto path = dir / name;
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  return path.string();
}

std::string write_temp_file(const std::string& name, const std::string& text) {
  return write_temp_file(name, std::vector<std::uint8_t>(text.begin(), text.end()));
}

}  // namespace mesen::avatar::test
