// Bone names of common rigs → VRM 1.0 humanoid bones. The names are those the rigs use
// (Mixamo's, VRoid Studio's, Blender rigify's deform bones); the expected bone is what each
// rig's documentation calls it.
#include <gtest/gtest.h>

#include "mesen/avatar/humanoid.hpp"

namespace mesen::avatar {
namespace {

struct Case {
  const char* name;
  const char* bone;  // "" for none
};

class RigName : public testing::TestWithParam<Case> {};

TEST_P(RigName, Maps) {
  const auto b = bone_from_rig_name(GetParam().name);
  if (std::string_view(GetParam().bone).empty()) EXPECT_FALSE(b) << bone_name(*b);
  else {
    ASSERT_TRUE(b) << GetParam().name;
    EXPECT_STREQ(bone_name(*b), GetParam().bone);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Rigs, RigName,
    testing::Values(
        // Mixamo
        Case{"mixamorig:Hips", "hips"}, Case{"mixamorig:Spine", "spine"}, Case{"mixamorig:Spine1", "chest"},
        Case{"mixamorig:Spine2", "upperChest"}, Case{"mixamorig:Neck", "neck"}, Case{"mixamorig:Head", "head"},
        Case{"mixamorig:LeftShoulder", "leftShoulder"}, Case{"mixamorig:LeftArm", "leftUpperArm"},
        Case{"mixamorig:LeftForeArm", "leftLowerArm"}, Case{"mixamorig:RightHand", "rightHand"},
        Case{"mixamorig:LeftUpLeg", "leftUpperLeg"}, Case{"mixamorig:LeftLeg", "leftLowerLeg"},
        Case{"mixamorig:RightToeBase", "rightToes"}, Case{"mixamorig:LeftHandThumb1", "leftThumbMetacarpal"},
        Case{"mixamorig:LeftHandIndex2", "leftIndexIntermediate"}, Case{"mixamorig:RightHandPinky3", "rightLittleDistal"},
        Case{"mixamorig_LeftEye", "leftEye"}, Case{"mixamorig1:Hips", "hips"},
        Case{"mixamorig:HeadTop_End", ""}, Case{"mixamorig:LeftHandThumb4", ""},
        // VRoid Studio
        Case{"J_Bip_C_Hips", "hips"}, Case{"J_Bip_C_UpperChest", "upperChest"}, Case{"J_Bip_L_UpperArm", "leftUpperArm"},
        Case{"J_Bip_R_LowerLeg", "rightLowerLeg"}, Case{"J_Bip_L_Thumb1", "leftThumbMetacarpal"},
        Case{"J_Bip_R_Little3", "rightLittleDistal"}, Case{"J_Adj_L_FaceEye", "leftEye"}, Case{"J_Bip_L_ToeBase", "leftToes"},
        Case{"J_Sec_L_Bust1", ""},
        // Blender rigify deform bones
        Case{"DEF-spine", "hips"}, Case{"DEF-spine.001", "spine"}, Case{"DEF-spine.003", "upperChest"},
        Case{"DEF-spine.006", "head"}, Case{"DEF-upper_arm.L", "leftUpperArm"}, Case{"DEF-forearm.R", "rightLowerArm"},
        Case{"DEF-thigh.L", "leftUpperLeg"}, Case{"DEF-shin.R", "rightLowerLeg"}, Case{"DEF-f_index.02.L", "leftIndexIntermediate"},
        Case{"DEF-thumb.01.R", "rightThumbMetacarpal"}, Case{"ORG-eye.L", "leftEye"}, Case{"DEF-upper_arm.L.001", ""},
        // plain names
        Case{"LeftLowerArm", "leftLowerArm"}, Case{"upperarm_l", "leftUpperArm"}, Case{"Head", "head"},
        Case{"Eye.R", "rightEye"}, Case{"Armature", ""}, Case{"Body", ""}));

TEST(HumanoidBones, NamesRoundTripAndRequiredCount) {
  int required = 0;
  for (int b = 0; b < kHumanoidBoneCount; ++b) {
    const auto bone = static_cast<HumanoidBone>(b);
    EXPECT_EQ(bone_from_name(bone_name(bone)), bone);
    required += is_required_bone(bone) ? 1 : 0;
  }
  EXPECT_EQ(required, 15);  // VRMC_vrm humanoid.md: 15 required bones
  EXPECT_EQ(humanoid_parent(HumanoidBone::leftEye), HumanoidBone::head);
  EXPECT_FALSE(humanoid_parent(HumanoidBone::hips));
}

}  // namespace
}  // namespace mesen::avatar
