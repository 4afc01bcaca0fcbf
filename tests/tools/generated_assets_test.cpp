// The committed default avatars and studio set, read back with tinygltf (not the project's own
// loader): VRM 1.0 data as the specification asks, morphs that move, valid skins, the set's
// anchors, and files equal to a fresh generation byte for byte.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include "avatar.hpp"
#include "studio.hpp"

namespace {

std::string asset(const std::string& rel) { return std::string(MESEN_ASSETS_DIR) + "/" + rel; }

std::vector<std::uint8_t> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

tinygltf::Model load(const std::string& path) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  const bool ok = loader.LoadBinaryFromFile(&model, &err, &warn, path);
  EXPECT_TRUE(ok) << path << ": " << err;
  return model;
}

// Reads accessor `index` as floats, `components` per element (normalized integers scaled).
std::vector<float> read_floats(const tinygltf::Model& m, int index) {
  const tinygltf::Accessor& acc = m.accessors.at(static_cast<std::size_t>(index));
  const tinygltf::BufferView& view = m.bufferViews.at(static_cast<std::size_t>(acc.bufferView));
  const std::uint8_t* p = m.buffers.at(static_cast<std::size_t>(view.buffer)).data.data() + view.byteOffset + acc.byteOffset;
  const int n = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(acc.type));
  const int size = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(acc.componentType));
  const std::size_t stride = view.byteStride ? view.byteStride : static_cast<std::size_t>(n * size);
  std::vector<float> out;
  for (std::size_t e = 0; e < acc.count; ++e)
    for (int c = 0; c < n; ++c) {
      const std::uint8_t* q = p + e * stride + static_cast<std::size_t>(c * size);
      switch (acc.componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: { float f; std::memcpy(&f, q, 4); out.push_back(f); break; }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { std::uint16_t u; std::memcpy(&u, q, 2); out.push_back(acc.normalized ? u / 65535.0F : u); break; }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: out.push_back(acc.normalized ? *q / 255.0F : *q); break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { std::uint32_t u; std::memcpy(&u, q, 4); out.push_back(static_cast<float>(u)); break; }
        default: ADD_FAILURE() << "unexpected component type " << acc.componentType;
      }
    }
  return out;
}

int node_named(const tinygltf::Model& m, const std::string& name) {
  for (std::size_t k = 0; k < m.nodes.size(); ++k)
    if (m.nodes[k].name == name) return static_cast<int>(k);
  return -1;
}

// VRM 1.0 humanoid.md, "List of humanoid bones": the required ones.
const char* const kRequiredBones[] = {"hips", "spine", "head", "leftUpperArm", "leftLowerArm", "leftHand",
                                      "rightUpperArm", "rightLowerArm", "rightHand", "leftUpperLeg", "leftLowerLeg",
                                      "leftFoot", "rightUpperLeg", "rightLowerLeg", "rightFoot"};

class DefaultAvatar : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override { model = load(asset("avatars/" + GetParam() + ".vrm")); }
  const tinygltf::Value& vrm() const { return model.extensions.at("VRMC_vrm"); }
  tinygltf::Model model;
};

TEST_P(DefaultAvatar, DeclaresVrm1WithMeta) {
  ASSERT_TRUE(model.extensions.count("VRMC_vrm"));
  const std::vector<std::string>& used = model.extensionsUsed;
  EXPECT_NE(std::find(used.begin(), used.end(), "VRMC_vrm"), used.end());
  EXPECT_EQ(vrm().Get("specVersion").Get<std::string>(), "1.0");
  const tinygltf::Value& meta = vrm().Get("meta");
  // meta.schema.json: name, authors (at least one) and licenseUrl are required.
  EXPECT_FALSE(meta.Get("name").Get<std::string>().empty());
  EXPECT_GE(meta.Get("authors").ArrayLen(), 1U);
  EXPECT_EQ(meta.Get("licenseUrl").Get<std::string>(), "https://vrm.dev/licenses/1.0/");
}

TEST_P(DefaultAvatar, MapsEveryRequiredBoneAndTheEyesToNodesInARestPose) {
  const tinygltf::Value& bones = vrm().Get("humanoid").Get("humanBones");
  std::vector<std::string> wanted(std::begin(kRequiredBones), std::end(kRequiredBones));
  for (const char* extra : {"leftEye", "rightEye", "neck", "chest", "upperChest", "leftShoulder", "rightShoulder", "leftToes", "rightToes"})
    wanted.push_back(extra);
  std::set<int> nodes;
  for (const std::string& bone : wanted) {
    ASSERT_TRUE(bones.Has(bone)) << bone;
    const int node = bones.Get(bone).Get("node").Get<int>();
    ASSERT_GE(node, 0);
    ASSERT_LT(node, static_cast<int>(model.nodes.size()));
    EXPECT_TRUE(nodes.insert(node).second) << bone << " shares a node";
    // VRM 1.0 rest pose: no rotation, no scale on the humanoid's nodes.
    const tinygltf::Node& n = model.nodes[static_cast<std::size_t>(node)];
    EXPECT_TRUE(n.rotation.empty() || (n.rotation[3] == 1.0)) << bone;
    EXPECT_TRUE(n.scale.empty()) << bone;
  }
  // The eyes hang from the head, so head turns carry them.
  const int head = bones.Get("head").Get("node").Get<int>();
  const auto& children = model.nodes[static_cast<std::size_t>(head)].children;
  for (const char* eye : {"leftEye", "rightEye"})
    EXPECT_NE(std::find(children.begin(), children.end(), bones.Get(eye).Get("node").Get<int>()), children.end()) << eye;
}

TEST_P(DefaultAvatar, StandsOnTheFloorFacingPlusZAtATalkShowHeight) {
  // Feet at y = 0, +z forward (VRM 1.0): the toes are in front of the ankles, left is +x.
  std::map<int, glm::vec3> world;
  std::vector<int> stack = model.scenes[0].nodes;
  for (const int root : stack) world[root] = glm::vec3(0.0F);
  while (!stack.empty()) {
    const int k = stack.back();
    stack.pop_back();
    const tinygltf::Node& n = model.nodes[static_cast<std::size_t>(k)];
    if (!n.translation.empty()) world[k] += glm::vec3(n.translation[0], n.translation[1], n.translation[2]);
    for (const int c : n.children) {
      world[c] = world[k];
      stack.push_back(c);
    }
  }
  const tinygltf::Value& bones = vrm().Get("humanoid").Get("humanBones");
  auto at = [&](const char* bone) { return world[bones.Get(bone).Get("node").Get<int>()]; };
  EXPECT_GT(at("leftToes").z, at("leftFoot").z);
  EXPECT_GT(at("leftHand").x, 0.4F);
  EXPECT_LT(at("rightHand").x, -0.4F);
  EXPECT_GT(at("head").y, 1.1F);
  EXPECT_LT(at("head").y, 1.4F);
  float lowest_m = 1e9F, highest_m = -1e9F;
  for (const tinygltf::Mesh& mesh : model.meshes)
    for (const tinygltf::Primitive& p : mesh.primitives) {
      const tinygltf::Accessor& acc = model.accessors[static_cast<std::size_t>(p.attributes.at("POSITION"))];
      lowest_m = std::min(lowest_m, static_cast<float>(acc.minValues[1]));
      highest_m = std::max(highest_m, static_cast<float>(acc.maxValues[1]));
    }
  EXPECT_NEAR(lowest_m, 0.0F, 0.01F);
  EXPECT_GT(highest_m, 1.4F);
  EXPECT_LT(highest_m, 1.75F);
}

TEST_P(DefaultAvatar, SkinsWeighFourJointsInRangeSummingToOneAndBindAtRest) {
  ASSERT_EQ(model.skins.size(), 1U);
  const tinygltf::Skin& skin = model.skins[0];
  int skinned = 0;
  for (const tinygltf::Node& node : model.nodes) {
    if (node.mesh < 0) continue;
    EXPECT_EQ(node.skin, 0) << node.name;
    for (const tinygltf::Primitive& p : model.meshes[static_cast<std::size_t>(node.mesh)].primitives) {
      const std::vector<float> joints = read_floats(model, p.attributes.at("JOINTS_0"));
      const std::vector<float> weights = read_floats(model, p.attributes.at("WEIGHTS_0"));
      ASSERT_EQ(joints.size(), weights.size());
      for (std::size_t v = 0; v < weights.size(); v += 4) {
        float sum = 0.0F;
        for (int k = 0; k < 4; ++k) {
          ASSERT_LT(joints[v + k], static_cast<float>(skin.joints.size()));
          ASSERT_GE(weights[v + k], 0.0F);
          sum += weights[v + k];
        }
        ASSERT_NEAR(sum, 1.0F, 1e-4F) << node.name << " vertex " << v / 4;
      }
      ++skinned;
    }
  }
  EXPECT_GT(skinned, 5);
  // Inverse bind matrices undo each joint's rest translation (rest rotations are identity).
  const std::vector<float> ibm = read_floats(model, skin.inverseBindMatrices);
  ASSERT_EQ(ibm.size(), 16 * skin.joints.size());
  std::map<int, glm::vec3> world;
  for (std::size_t j = 0; j < skin.joints.size(); ++j) {
    const int node = skin.joints[j];
    glm::vec3 t(0.0F);
    for (int k = node; k >= 0;) {
      const auto& n = model.nodes[static_cast<std::size_t>(k)];
      if (!n.translation.empty()) t += glm::vec3(n.translation[0], n.translation[1], n.translation[2]);
      int parent = -1;
      for (std::size_t q = 0; q < model.nodes.size(); ++q)
        for (const int c : model.nodes[q].children)
          if (c == k) parent = static_cast<int>(q);
      k = parent;
    }
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(ibm[16 * j + 12 + static_cast<std::size_t>(c)], -t[c], 1e-5F) << j;
  }
}

// The delta of morph target `target` of the mesh on `node`, largest over all its vertices (m).
float largest_delta_m(const tinygltf::Model& m, int node, int target) {
  float largest = 0.0F;
  for (const tinygltf::Primitive& p : m.meshes[static_cast<std::size_t>(m.nodes[static_cast<std::size_t>(node)].mesh)].primitives) {
    const std::vector<float> d = read_floats(m, p.targets.at(static_cast<std::size_t>(target)).at("POSITION"));
    for (std::size_t k = 0; k < d.size(); k += 3) largest = std::max(largest, glm::length(glm::vec3(d[k], d[k + 1], d[k + 2])));
  }
  return largest;
}

TEST_P(DefaultAvatar, VisemeAndBlinkExpressionsMoveNamedMorphTargets) {
  const tinygltf::Value& preset = vrm().Get("expressions").Get("preset");
  for (const char* name : {"aa", "ih", "ou", "ee", "oh", "blink", "blinkLeft", "blinkRight"}) {
    ASSERT_TRUE(preset.Has(name)) << name;
    const tinygltf::Value& binds = preset.Get(name).Get("morphTargetBinds");
    ASSERT_GE(binds.ArrayLen(), 1U) << name;
    const int node = binds.Get(0).Get("node").Get<int>();
    const int index = binds.Get(0).Get("index").Get<int>();
    ASSERT_GE(model.nodes.at(static_cast<std::size_t>(node)).mesh, 0);
    const tinygltf::Mesh& mesh = model.meshes[static_cast<std::size_t>(model.nodes[static_cast<std::size_t>(node)].mesh)];
    for (const tinygltf::Primitive& p : mesh.primitives) ASSERT_LT(index, static_cast<int>(p.targets.size())) << name;
    // The glTF convention for target names: mesh.extras.targetNames.
    EXPECT_EQ(mesh.extras.Get("targetNames").Get(index).Get<std::string>(), name);
    EXPECT_GT(largest_delta_m(model, node, index), 0.002F) << name << " barely moves anything";
  }
}

TEST_P(DefaultAvatar, LooksAtWithTheEyeBones) {
  const tinygltf::Value& look_at = vrm().Get("lookAt");
  EXPECT_EQ(look_at.Get("type").Get<std::string>(), "bone");
  EXPECT_EQ(look_at.Get("offsetFromHeadBone").ArrayLen(), 3U);
  for (const char* map : {"rangeMapHorizontalInner", "rangeMapHorizontalOuter", "rangeMapVerticalDown", "rangeMapVerticalUp"}) {
    EXPECT_GT(look_at.Get(map).Get("inputMaxValue").GetNumberAsDouble(), 0.0) << map;
    EXPECT_GT(look_at.Get(map).Get("outputScale").GetNumberAsDouble(), 0.0) << map;
  }
  // The eyeballs follow only the eye joints, so turning those bones turns the irises.
  const tinygltf::Value& bones = vrm().Get("humanoid").Get("humanBones");
  std::set<float> eye_joints;
  for (const char* eye : {"leftEye", "rightEye"}) {
    const int node = bones.Get(eye).Get("node").Get<int>();
    const auto& joints = model.skins[0].joints;
    eye_joints.insert(static_cast<float>(std::find(joints.begin(), joints.end(), node) - joints.begin()));
  }
  const int eyes = node_named(model, GetParam() + "_eyes");
  ASSERT_GE(eyes, 0);
  for (const tinygltf::Primitive& p : model.meshes[static_cast<std::size_t>(model.nodes[static_cast<std::size_t>(eyes)].mesh)].primitives) {
    const std::vector<float> joints = read_floats(model, p.attributes.at("JOINTS_0"));
    const std::vector<float> weights = read_floats(model, p.attributes.at("WEIGHTS_0"));
    for (std::size_t k = 0; k < joints.size(); k += 4) {
      ASSERT_TRUE(eye_joints.count(joints[k]));
      ASSERT_NEAR(weights[k], 1.0F, 1e-6F);
    }
  }
}

TEST_P(DefaultAvatar, BlinkBringsTheLashLineBelowTheEyeCentre) {
  const tinygltf::Value& binds = vrm().Get("expressions").Get("preset").Get("blink").Get("morphTargetBinds");
  const int node = binds.Get(0).Get("node").Get<int>();
  const int index = binds.Get(0).Get("index").Get<int>();
  const tinygltf::Mesh& mesh = model.meshes[static_cast<std::size_t>(model.nodes[static_cast<std::size_t>(node)].mesh)];
  const tinygltf::Value& bones = vrm().Get("humanoid").Get("humanBones");
  float eye_y = 0.0F;
  for (int k = bones.Get("leftEye").Get("node").Get<int>(); k >= 0;) {
    const auto& n = model.nodes[static_cast<std::size_t>(k)];
    if (!n.translation.empty()) eye_y += static_cast<float>(n.translation[1]);
    int parent = -1;
    for (std::size_t q = 0; q < model.nodes.size(); ++q)
      for (const int c : model.nodes[q].children)
        if (c == k) parent = static_cast<int>(q);
    k = parent;
  }
  // The lash primitive (material "lash"): open, all above the eye centre; closed, some below.
  for (const tinygltf::Primitive& p : mesh.primitives) {
    if (model.materials[static_cast<std::size_t>(p.material)].name != "lash") continue;
    const std::vector<float> pos = read_floats(model, p.attributes.at("POSITION"));
    const std::vector<float> d = read_floats(model, p.targets.at(static_cast<std::size_t>(index)).at("POSITION"));
    float open_lowest = 1e9F, closed_lowest = 1e9F;
    for (std::size_t k = 1; k < pos.size(); k += 3) {
      open_lowest = std::min(open_lowest, pos[k]);
      closed_lowest = std::min(closed_lowest, pos[k] + d[k]);
    }
    EXPECT_GT(open_lowest, eye_y);
    EXPECT_LT(closed_lowest, eye_y);
    return;
  }
  FAIL() << "no lash primitive on the blink mesh";
}

TEST_P(DefaultAvatar, IsTheGeneratorsOutputByteForByte) {
  const mesen::assets::CharacterSpec spec = GetParam() == "host"    ? mesen::assets::host_spec()
                                            : GetParam() == "guest" ? mesen::assets::guest_spec()
                                                                    : mesen::assets::panelist_spec();
  const std::vector<std::uint8_t> fresh = mesen::assets::avatar_vrm_bytes(mesen::assets::build_avatar(spec));
  const std::vector<std::uint8_t> committed = read_bytes(asset("avatars/" + GetParam() + ".vrm"));
  EXPECT_EQ(fresh.size(), committed.size());
  EXPECT_TRUE(fresh == committed) << "regenerate with mesen_make_assets --assets assets (assets/avatars/README.md)";
  EXPECT_LT(committed.size(), 1500U * 1024U);
}

INSTANTIATE_TEST_SUITE_P(HostGuestAndPanelist, DefaultAvatar, ::testing::Values("host", "guest", "panelist"));

TEST(StudioSet, SeatsFaceEachOtherTurnedTowardTheAudience) {
  const tinygltf::Model model = load(asset("set/studio.glb"));
  const int a = node_named(model, "seat_a"), b = node_named(model, "seat_b");
  ASSERT_GE(a, 0);
  ASSERT_GE(b, 0);
  auto position = [&](int k) {
    const auto& t = model.nodes[static_cast<std::size_t>(k)].translation;
    return glm::vec3(t[0], t[1], t[2]);
  };
  auto forward = [&](int k) {
    const auto& r = model.nodes[static_cast<std::size_t>(k)].rotation;
    const glm::quat q(static_cast<float>(r[3]), static_cast<float>(r[0]), static_cast<float>(r[1]), static_cast<float>(r[2]));
    return q * glm::vec3(0.0F, 0.0F, 1.0F);
  };
  EXPECT_NEAR(glm::length(position(b) - position(a)), 1.4F, 0.05F);
  for (const auto& [self, other] : {std::pair{a, b}, std::pair{b, a}}) {
    const glm::vec3 to_partner = glm::normalize(position(other) - position(self));
    const float off_deg = glm::degrees(std::acos(glm::dot(forward(self), to_partner)));
    EXPECT_GT(off_deg, 30.0F);  // turned from face-to-face...
    EXPECT_LT(off_deg, 45.0F);
    EXPECT_GT(forward(self).z, 0.4F);  // ...toward the audience and cameras at +z
  }
  for (const char* name : {"seat_a_hips", "seat_b_hips", "camera_wide", "camera_twoshot", "camera_closeup_a", "camera_closeup_b"})
    EXPECT_GE(node_named(model, name), 0) << name;
  ASSERT_TRUE(model.extensions.count("KHR_lights_punctual"));
  EXPECT_GE(model.lights.size(), 4U);
}

TEST(StudioSet, IsTheGeneratorsOutputByteForByte) {
  const std::vector<std::uint8_t> fresh = mesen::assets::studio_glb_bytes(mesen::assets::make_studio(2));
  EXPECT_TRUE(fresh == read_bytes(asset("set/studio.glb"))) << "regenerate with mesen_make_assets --assets assets";
  const std::vector<std::uint8_t> three = mesen::assets::studio_glb_bytes(mesen::assets::make_studio(3));
  EXPECT_TRUE(three == read_bytes(asset("set/studio_three.glb"))) << "regenerate with mesen_make_assets --assets assets";
}

// The three-seat set: every seat sees both others within 60° of where it faces (a head turn the
// gaze model splits between head and eyes), faces the audience's side, and has its anchors.
TEST(StudioSet, ThreeSeatsSeeEachOther) {
  const tinygltf::Model model = load(asset("set/studio_three.glb"));
  const int seats[3] = {node_named(model, "seat_a"), node_named(model, "seat_b"), node_named(model, "seat_c")};
  for (const int s : seats) ASSERT_GE(s, 0);
  // glTF leaves out a default translation or rotation.
  auto position = [&](int k) {
    const auto& t = model.nodes[static_cast<std::size_t>(k)].translation;
    return t.empty() ? glm::vec3(0.0F) : glm::vec3(t[0], t[1], t[2]);
  };
  auto forward = [&](int k) {
    const auto& r = model.nodes[static_cast<std::size_t>(k)].rotation;
    if (r.empty()) return glm::vec3(0.0F, 0.0F, 1.0F);
    const glm::quat q(static_cast<float>(r[3]), static_cast<float>(r[0]), static_cast<float>(r[1]), static_cast<float>(r[2]));
    return q * glm::vec3(0.0F, 0.0F, 1.0F);
  };
  for (int self = 0; self < 3; ++self) {
    EXPECT_GT(forward(seats[self]).z, -0.1F) << "seat " << self << " turns its back on the audience";
    for (int other = 0; other < 3; ++other) {
      if (other == self) continue;
      const glm::vec3 to_other = glm::normalize(position(seats[other]) - position(seats[self]));
      const float off_deg = glm::degrees(std::acos(glm::dot(forward(seats[self]), to_other)));
      EXPECT_LT(off_deg, 60.0F) << "seat " << self << " to seat " << other;
      EXPECT_GT(glm::length(position(seats[other]) - position(seats[self])), 1.0F) << "armchairs overlap";
    }
  }
  for (const char* name : {"seat_a_hips", "seat_b_hips", "seat_c_hips", "camera_wide", "camera_twoshot", "camera_closeup_a",
                           "camera_closeup_b", "camera_closeup_c", "key_light_c", "back_light_c"})
    EXPECT_GE(node_named(model, name), 0) << name;
}

}  // namespace
