// The render tests' avatar (test_avatar.hpp), as a GLB through the real loader.
#include "test_avatar.hpp"

#include "gltf_builder.hpp"
#include "mesen/avatar/load.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>

namespace mesen::render::test {
namespace {

using avatar::test::GltfBuilder;

struct Geometry {
  std::vector<float> positions, normals;
  std::vector<uint16_t> indices;
  void vertex(const glm::vec3& p, const glm::vec3& n) {
    positions.insert(positions.end(), {p.x, p.y, p.z});
    normals.insert(normals.end(), {n.x, n.y, n.z});
  }
  uint16_t count() const { return static_cast<uint16_t>(positions.size() / 3); }
};

// A box's six faces, four vertices each with the face's normal, counter-clockwise from outside.
void add_box(Geometry& g, const glm::vec3& centre, const glm::vec3& size) {
  const glm::vec3 h = 0.5f * size;
  const glm::vec3 axes[3] = {{h.x, 0, 0}, {0, h.y, 0}, {0, 0, h.z}};
  for (int axis = 0; axis < 3; ++axis)
    for (const float sign : {1.0f, -1.0f}) {
      const glm::vec3 n = sign * glm::normalize(axes[axis]);
      const glm::vec3 a = sign * axes[(axis + 1) % 3];  // a × b points along n
      const glm::vec3 b = axes[(axis + 2) % 3];
      const glm::vec3 c = centre + sign * axes[axis];
      const uint16_t base = g.count();
      for (const glm::vec3 corner : {c - a - b, c + a - b, c + a + b, c - a + b}) g.vertex(corner, n);
      for (const int i : {0, 1, 2, 0, 2, 3}) g.indices.push_back(static_cast<uint16_t>(base + i));
    }
}

// The arm tube in the mesh frame (= model frame: the arm node is a root), with its influences.
constexpr int ring_sides = 12;
const float ring_x[] = {shoulder_x_m, 0.275f, 0.35f, 0.425f, elbow_x_m, 0.475f, 0.55f, 0.625f, hand_x_m};
constexpr uint16_t upper_arm_joint = 298;
constexpr uint16_t lower_arm_joint = 299;
constexpr int skin_joint_count = 300;

}  // namespace

std::vector<uint8_t> test_avatar_vrm() {
  GltfBuilder b;
  Geometry arm;
  std::vector<uint16_t> joints;
  std::vector<float> weights;
  for (const float x : ring_x)
    for (int k = 0; k < ring_sides; ++k) {
      const float theta = 2.0f * float(M_PI) * float(k) / ring_sides;  // 0 front (+Z), 90° top (+Y)
      const glm::vec3 n(0.0f, std::sin(theta), std::cos(theta));
      arm.vertex(glm::vec3(x, arm_y_m, 0.0f) + arm_radius_m * n, n);
      const float lower = x < elbow_x_m ? 0.0f : x > elbow_x_m ? 1.0f : 0.5f;
      joints.insert(joints.end(), {upper_arm_joint, lower_arm_joint, 0, 0});
      weights.insert(weights.end(), {1.0f - lower, lower, 0.0f, 0.0f});
    }
  for (int i = 0; i + 1 < int(std::size(ring_x)); ++i)
    for (int k = 0; k < ring_sides; ++k) {
      const auto at = [&](int ring, int side) { return uint16_t(ring * ring_sides + (side % ring_sides)); };
      // (x, θ) → (x + 1, θ) → (x + 1, θ + 1): +X then up the front, so (+X) × (+Y) = +Z outward.
      for (const uint16_t v : {at(i, k), at(i + 1, k), at(i + 1, k + 1), at(i, k), at(i + 1, k + 1), at(i, k + 1)})
        arm.indices.push_back(v);
    }
  const int arm_pos = b.floats(arm.positions, "VEC3", true);
  const int arm_nrm = b.floats(arm.normals, "VEC3");
  const int arm_joints = b.u16s(joints, "VEC4");
  const int arm_weights = b.floats(weights, "VEC4");
  const int arm_idx = b.u16s(arm.indices, "SCALAR");
  // Inverse bind matrices: hips at (0, 1, 0) for the dummies, then the upper and lower arm.
  std::vector<float> ibm;
  const auto translation = [&](float x, float y) { ibm.insert(ibm.end(), {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, y, 0, 1}); };
  for (int j = 0; j < upper_arm_joint; ++j) translation(0.0f, -1.0f);
  translation(-shoulder_x_m, -arm_y_m);
  translation(-elbow_x_m, -arm_y_m);
  const int arm_ibm = b.floats(ibm, "MAT4");

  // The face in the head's frame (the face node is the head's child at its origin).
  Geometry face;
  add_box(face, glm::vec3(0.0f), {0.2f, 0.2f, 0.1f});
  const uint16_t mouth_first = face.count();
  add_box(face, mouth_centre_m - head_m, mouth_size_m);
  std::vector<float> drop(face.positions.size(), 0.0f);
  for (size_t v = mouth_first; v < face.count(); ++v) drop[v * 3 + 1] = -mouth_drop_m;
  const int face_pos = b.floats(face.positions, "VEC3", true);
  const int face_nrm = b.floats(face.normals, "VEC3");
  const int face_idx = b.u16s(face.indices, "SCALAR");
  const int face_drop = b.floats(drop, "VEC3", true);

  // Nodes in tests/avatar's TestNode order (so its humanoid bone list fits), then the face.
  const std::string nodes = R"(
  {"name": "Arm", "mesh": 0, "skin": 0},
  {"name": "Hips", "translation": [0, 1.0, 0], "children": [2, 6, 9]},
  {"name": "Spine", "translation": [0, 0.1, 0], "children": [3, 12, 15]},
  {"name": "Head", "translation": [0, 0.5, 0], "children": [4, 5, 18]},
  {"name": "LeftEye", "translation": [0.03, 0.05, 0.08]},
  {"name": "RightEye", "translation": [-0.03, 0.05, 0.08]},
  {"name": "LeftUpperLeg", "translation": [0.1, -0.05, 0], "children": [7]},
  {"name": "LeftLowerLeg", "translation": [0, -0.45, 0], "children": [8]},
  {"name": "LeftFoot", "translation": [0, -0.45, 0]},
  {"name": "RightUpperLeg", "translation": [-0.1, -0.05, 0], "children": [10]},
  {"name": "RightLowerLeg", "translation": [0, -0.45, 0], "children": [11]},
  {"name": "RightFoot", "translation": [0, -0.45, 0]},
  {"name": "LeftUpperArm", "translation": [0.2, 0.4, 0], "children": [13]},
  {"name": "LeftLowerArm", "translation": [0.25, 0, 0], "children": [14]},
  {"name": "LeftHand", "translation": [0.25, 0, 0]},
  {"name": "RightUpperArm", "translation": [-0.2, 0.4, 0], "children": [16]},
  {"name": "RightLowerArm", "translation": [-0.25, 0, 0], "children": [17]},
  {"name": "RightHand", "translation": [-0.25, 0, 0]},
  {"name": "Face", "mesh": 1})";
  std::string skin_joints;
  for (int j = 0; j < skin_joint_count; ++j)
    skin_joints += (j ? ", " : "") + std::to_string(j < upper_arm_joint ? 1 : j == upper_arm_joint ? 12 : 13);

  const std::string members = fmt::format(
      R"("scene": 0, "scenes": [{{"nodes": [0, 1]}}],
"nodes": [{}],
"meshes": [
  {{"name": "Arm", "primitives": [{{"attributes": {{"POSITION": {}, "NORMAL": {}, "JOINTS_0": {}, "WEIGHTS_0": {}}},
    "indices": {}, "material": 0}}]}},
  {{"name": "Face", "primitives": [{{"attributes": {{"POSITION": {}, "NORMAL": {}}}, "indices": {}, "material": 1,
    "targets": [{{"POSITION": {}}}]}}], "extras": {{"targetNames": ["aa"]}}}}],
"skins": [{{"joints": [{}], "inverseBindMatrices": {}}}],
"materials": [
  {{"name": "ArmToon", "pbrMetallicRoughness": {{"baseColorFactor": [{}, {}, {}, 1]}},
    "extensions": {{"VRMC_materials_mtoon": {{"specVersion": "1.0", "shadeColorFactor": [{}, {}, {}],
      "shadingToonyFactor": 0.95, "shadingShiftFactor": 0, "parametricRimColorFactor": [0, 0, 0],
      "outlineWidthMode": "worldCoordinates", "outlineWidthFactor": {}, "outlineColorFactor": [{}, {}, {}],
      "outlineLightingMixFactor": 0}}}}}},
  {{"name": "FacePbr", "pbrMetallicRoughness": {{"baseColorFactor": [{}, {}, {}, 1], "metallicFactor": 0,
    "roughnessFactor": 1}}}}],
"extensionsUsed": ["VRMC_vrm", "VRMC_materials_mtoon"],
"extensions": {{"VRMC_vrm": {{"specVersion": "1.0",
  "meta": {{"name": "RenderTest", "authors": ["mesen"], "licenseUrl": "https://vrm.dev/licenses/1.0/"}},
  "humanoid": {{"humanBones": {{{}}}}},
  "expressions": {{"preset": {{"aa": {{"morphTargetBinds": [{{"node": 18, "index": 0, "weight": 1.0}}]}}}}}}}}}})",
      nodes, arm_pos, arm_nrm, arm_joints, arm_weights, arm_idx, face_pos, face_nrm, face_idx, face_drop, skin_joints,
      arm_ibm, arm_lit_color.r, arm_lit_color.g, arm_lit_color.b, arm_shade_color.r, arm_shade_color.g,
      arm_shade_color.b, outline_width_m, arm_outline_color.r, arm_outline_color.g, arm_outline_color.b, face_color.r,
      face_color.g, face_color.b, avatar::test::vrm1_human_bones());
  return b.glb(members);
}

avatar::AvatarModel load_test_avatar() { return avatar::load_avatar_from_memory(test_avatar_vrm(), "render_test.vrm"); }

}  // namespace mesen::render::test
