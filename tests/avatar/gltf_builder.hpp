// Small glTF/VRM files made in code for the avatar tests: binary data goes in through typed
// accessors, the rest of the JSON is written by the test, and out comes a GLB (or .gltf text
// with the buffer as a data URI). Nothing downloaded, every number visible in the test.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace mesen::avatar::test {

class GltfBuilder {
 public:
  // Each adds a bufferView and an accessor and returns the accessor's index.
  int floats(const std::vector<float>& values, const std::string& type, bool min_max = false);
  int u16s(const std::vector<std::uint16_t>& values, const std::string& type);
  int u8s(const std::vector<std::uint8_t>& values, const std::string& type);
  int u32s(const std::vector<std::uint32_t>& values, const std::string& type);

  // `members` is the rest of the top-level object: "\"nodes\": [...], \"meshes\": [...]".
  std::vector<std::uint8_t> glb(const std::string& members) const;
  std::string gltf_text(const std::string& members) const;  // buffer as a base64 data URI
  std::string json(const std::string& members, const std::string& buffer_uri) const;

 private:
  int add(const void* data, std::size_t bytes, int component_type, std::size_t count, const std::string& type,
          const std::string& min_max);
  std::vector<std::uint8_t> bin_;
  std::vector<std::string> views_, accessors_;
};

// A humanoid skeleton (hips … hands, eyes) with a skinned strip on hips and spine that has two
// morph targets, and the JSON members for it. `facing_minus_z` mirrors x and z (VRM 0.x).
struct TestAvatar {
  std::string members;  // nodes, meshes, skins, scenes, materials
  int body_node = 0;
  int second_body_node = -1;  // another node showing the same mesh (VRM 0.x bind trap)
};
TestAvatar make_test_avatar(GltfBuilder& b, bool facing_minus_z = false, bool second_instance = false,
                            bool eyes = true);

// Node indices in make_test_avatar's skeleton.
enum TestNode {
  kBody = 0, kHips, kSpine, kHead, kLeftEye, kRightEye, kLeftUpperLeg, kLeftLowerLeg, kLeftFoot, kRightUpperLeg,
  kRightLowerLeg, kRightFoot, kLeftUpperArm, kLeftLowerArm, kLeftHand, kRightUpperArm, kRightLowerArm, kRightHand,
  kTestNodeCount
};

// "hips": {"node": 1}, … for VRMC_vrm.humanoid.humanBones (eyes only when `eyes`).
std::string vrm1_human_bones(bool eyes = true);
// [{"bone": "hips", "node": 1}, …] for VRM.humanoid.humanBones.
std::string vrm0_human_bones(bool eyes = true);

std::string write_temp_file(const std::string& name, const std::vector<std::uint8_t>& bytes);
std::string write_temp_file(const std::string& name, const std::string& text);

}  // namespace mesen::avatar::test
