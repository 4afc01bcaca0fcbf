// The VRM 1.0 humanoid skeleton (VRMC_vrm §humanoid): which node is which bone. VRM files say it;
// plain glTF files get it from bone names (Mixamo, VRoid, Blender rigify) or a mapping file.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mesen::avatar {

// VRM 1.0's 55 bones, in the spec's order (torso, head, legs, arms, fingers).
enum class HumanoidBone {
  hips, spine, chest, upperChest, neck, head, leftEye, rightEye, jaw,
  leftUpperLeg, leftLowerLeg, leftFoot, leftToes, rightUpperLeg, rightLowerLeg, rightFoot, rightToes,
  leftShoulder, leftUpperArm, leftLowerArm, leftHand, rightShoulder, rightUpperArm, rightLowerArm, rightHand,
  leftThumbMetacarpal, leftThumbProximal, leftThumbDistal,
  leftIndexProximal, leftIndexIntermediate, leftIndexDistal,
  leftMiddleProximal, leftMiddleIntermediate, leftMiddleDistal,
  leftRingProximal, leftRingIntermediate, leftRingDistal,
  leftLittleProximal, leftLittleIntermediate, leftLittleDistal,
  rightThumbMetacarpal, rightThumbProximal, rightThumbDistal,
  rightIndexProximal, rightIndexIntermediate, rightIndexDistal,
  rightMiddleProximal, rightMiddleIntermediate, rightMiddleDistal,
  rightRingProximal, rightRingIntermediate, rightRingDistal,
  rightLittleProximal, rightLittleIntermediate, rightLittleDistal,
};
inline constexpr int kHumanoidBoneCount = 55;

const char* bone_name(HumanoidBone bone);  // the VRM 1.0 name: "leftUpperArm"
std::optional<HumanoidBone> bone_from_name(std::string_view vrm1_name);
// VRM 1.0 requires these 15 (hips spine head, upper/lower legs and feet, upper/lower arms, hands).
bool is_required_bone(HumanoidBone bone);
// The nearest humanoid ancestor in the VRM hierarchy (chest's parent is spine; a missing
// optional bone's children hang on its parent). nullopt for hips.
std::optional<HumanoidBone> humanoid_parent(HumanoidBone bone);

enum class HumanoidSource { none, vrm1, vrm0, bone_names, mapping_file };
const char* source_name(HumanoidSource source);

struct Humanoid {
  HumanoidSource source = HumanoidSource::none;
  std::array<int, kHumanoidBoneCount> node_of_bone = filled(-1);  // -1: absent

  int node(HumanoidBone bone) const { return node_of_bone[static_cast<int>(bone)]; }
  bool has(HumanoidBone bone) const { return node(bone) >= 0; }
  int bone_count() const;
  std::vector<HumanoidBone> missing_required() const;
  bool has_eyes() const { return has(HumanoidBone::leftEye) && has(HumanoidBone::rightEye); }

 private:
  static constexpr std::array<int, kHumanoidBoneCount> filled(int v) {
    std::array<int, kHumanoidBoneCount> a{};
    for (int& x : a) x = v;
    return a;
  }
};

// A humanoid map for a plain glTF file, from a small text file: one `bone = node name` a line
// (VRM 1.0 bone names), '#' starts a comment. Names a node by its exact glTF name.
struct HumanoidMapping {
  std::string source;  // the mapping file's name, for messages
  std::vector<std::pair<HumanoidBone, std::string>> node_name_of_bone;
};
// Throws AvatarError naming `source_name` and the line when a line is not `bone = name`.
HumanoidMapping parse_humanoid_mapping(std::string_view text, const std::string& source_name);
HumanoidMapping read_humanoid_mapping_file(const std::string& path);

// The humanoid bone a node's name means in a common rig's naming, or nullopt. Knows Mixamo
// ("mixamorig:LeftForeArm"), VRoid ("J_Bip_L_LowerArm", "J_Adj_L_FaceEye"), Blender rigify
// ("DEF-forearm.L", "DEF-spine.003") and plain names ("LeftLowerArm", "lowerarm_l", "Head").
std::optional<HumanoidBone> bone_from_rig_name(std::string_view node_name);

}  // namespace mesen::avatar
