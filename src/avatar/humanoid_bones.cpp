// The VRM 1.0 humanoid's bone names and hierarchy (VRMC_vrm humanoid.md, "List of humanoid
// bones"), and mapping files for plain glTF rigs.
#include <fstream>
#include <sstream>

#include "mesen/avatar/humanoid.hpp"
#include "mesen/avatar/load.hpp"

namespace mesen::avatar {
namespace {

struct BoneInfo {
  const char* name;
  bool required;
  int parent;  // index into kBones, -1 for hips
};

using B = HumanoidBone;
constexpr int i(B b) { return static_cast<int>(b); }

// In enum order. Parents as the spec's hierarchy: eyes and jaw on head, shoulders on upperChest.
constexpr BoneInfo kBones[kHumanoidBoneCount] = {
    {"hips", true, -1}, {"spine", true, i(B::hips)}, {"chest", false, i(B::spine)},
    {"upperChest", false, i(B::chest)}, {"neck", false, i(B::upperChest)}, {"head", true, i(B::neck)},
    {"leftEye", false, i(B::head)}, {"rightEye", false, i(B::head)}, {"jaw", false, i(B::head)},
    {"leftUpperLeg", true, i(B::hips)}, {"leftLowerLeg", true, i(B::leftUpperLeg)},
    {"leftFoot", true, i(B::leftLowerLeg)}, {"leftToes", false, i(B::leftFoot)},
    {"rightUpperLeg", true, i(B::hips)}, {"rightLowerLeg", true, i(B::rightUpperLeg)},
    {"rightFoot", true, i(B::rightLowerLeg)}, {"rightToes", false, i(B::rightFoot)},
    {"leftShoulder", false, i(B::upperChest)}, {"leftUpperArm", true, i(B::leftShoulder)},
    {"leftLowerArm", true, i(B::leftUpperArm)}, {"leftHand", true, i(B::leftLowerArm)},
    {"rightShoulder", false, i(B::upperChest)}, {"rightUpperArm", true, i(B::rightShoulder)},
    {"rightLowerArm", true, i(B::rightUpperArm)}, {"rightHand", true, i(B::rightLowerArm)},
    {"leftThumbMetacarpal", false, i(B::leftHand)}, {"leftThumbProximal", false, i(B::leftThumbMetacarpal)},
    {"leftThumbDistal", false, i(B::leftThumbProximal)},
    {"leftIndexProximal", false, i(B::leftHand)}, {"leftIndexIntermediate", false, i(B::leftIndexProximal)},
    {"leftIndexDistal", false, i(B::leftIndexIntermediate)},
    {"leftMiddleProximal", false, i(B::leftHand)}, {"leftMiddleIntermediate", false, i(B::leftMiddleProximal)},
    {"leftMiddleDistal", false, i(B::leftMiddleIntermediate)},
    {"leftRingProximal", false, i(B::leftHand)}, {"leftRingIntermediate", false, i(B::leftRingProximal)},
    {"leftRingDistal", false, i(B::leftRingIntermediate)},
    {"leftLittleProximal", false, i(B::leftHand)}, {"leftLittleIntermediate", false, i(B::leftLittleProximal)},
    {"leftLittleDistal", false, i(B::leftLittleIntermediate)},
    {"rightThumbMetacarpal", false, i(B::rightHand)}, {"rightThumbProximal", false, i(B::rightThumbMetacarpal)},
    {"rightThumbDistal", false, i(B::rightThumbProximal)},
    {"rightIndexProximal", false, i(B::rightHand)}, {"rightIndexIntermediate", false, i(B::rightIndexProximal)},
    {"rightIndexDistal", false, i(B::rightIndexIntermediate)},
    {"rightMiddleProximal", false, i(B::rightHand)}, {"rightMiddleIntermediate", false, i(B::rightMiddleProximal)},
    {"rightMiddleDistal", false, i(B::rightMiddleIntermediate)},
    {"rightRingProximal", false, i(B::rightHand)}, {"rightRingIntermediate", false, i(B::rightRingProximal)},
    {"rightRingDistal", false, i(B::rightRingIntermediate)},
    {"rightLittleProximal", false, i(B::rightHand)}, {"rightLittleIntermediate", false, i(B::rightLittleProximal)},
    {"rightLittleDistal", false, i(B::rightLittleIntermediate)},
};

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return std::string(s.substr(b, e - b + 1));
}

}  // namespace

const char* bone_name(HumanoidBone bone) { return kBones[static_cast<int>(bone)].name; }

std::optional<HumanoidBone> bone_from_name(std::string_view vrm1_name) {
  for (int k = 0; k < kHumanoidBoneCount; ++k)
    if (vrm1_name == kBones[k].name) return static_cast<HumanoidBone>(k);
  return std::nullopt;
}

bool is_required_bone(HumanoidBone bone) { return kBones[static_cast<int>(bone)].required; }

std::optional<HumanoidBone> humanoid_parent(HumanoidBone bone) {
  const int parent = kBones[static_cast<int>(bone)].parent;
  if (parent < 0) return std::nullopt;
  return static_cast<HumanoidBone>(parent);
}

const char* source_name(HumanoidSource source) {
  switch (source) {
    case HumanoidSource::vrm1: return "VRM 1.0 humanoid";
    case HumanoidSource::vrm0: return "VRM 0.x humanoid";
    case HumanoidSource::bone_names: return "bone names";
    case HumanoidSource::mapping_file: return "mapping file";
    case HumanoidSource::none: break;
  }
  return "none";
}

int Humanoid::bone_count() const {
  int n = 0;
  for (const int node : node_of_bone) n += node >= 0 ? 1 : 0;
  return n;
}

std::vector<HumanoidBone> Humanoid::missing_required() const {
  std::vector<HumanoidBone> missing;
  for (int k = 0; k < kHumanoidBoneCount; ++k)
    if (kBones[k].required && node_of_bone[static_cast<std::size_t>(k)] < 0) missing.push_back(static_cast<HumanoidBone>(k));
  return missing;
}

HumanoidMapping parse_humanoid_mapping(std::string_view text, const std::string& source) {
  HumanoidMapping mapping;
  mapping.source = source;
  std::istringstream lines{std::string(text)};
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    const std::string where = "bone map '" + source + "', line " + std::to_string(number) + ": ";
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    if (trim(line).empty()) continue;
    const auto eq = line.find('=');
    if (eq == std::string::npos) throw AvatarError(where + "expected 'bone = node name'");
    const std::string bone = trim(std::string_view(line).substr(0, eq));
    const std::string node = trim(std::string_view(line).substr(eq + 1));
    const auto b = bone_from_name(bone);
    if (!b) throw AvatarError(where + "'" + bone + "' is not a VRM 1.0 humanoid bone (hips, spine, leftUpperArm, …)");
    if (node.empty()) throw AvatarError(where + "no node name after '='");
    mapping.node_name_of_bone.emplace_back(*b, node);
  }
  return mapping;
}

HumanoidMapping read_humanoid_mapping_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw AvatarError("bone map '" + path + "': cannot open it");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_humanoid_mapping(text.str(), path);
}

}  // namespace mesen::avatar
