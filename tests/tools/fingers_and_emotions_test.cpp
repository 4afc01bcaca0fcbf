// The default avatars' finger bones and their angry and sad expressions, read with the
// project's own loader and posed with its pose code (avatar::evaluate_pose, skinned on the CPU
// as the renderer's shader does): every VRM 1.0 finger bone is there and runs out from the hand,
// a finger bone bends its strip of the mitten and leaves the palm, and the new expressions are
// presets that move the face the way their names say.
#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include "mesen/avatar/humanoid.hpp"
#include "mesen/avatar/load.hpp"
#include "mesen/avatar/pose.hpp"

namespace {

using mesen::avatar::HumanoidBone;

std::string avatar_path(const std::string& id) { return std::string(MESEN_ASSETS_DIR) + "/avatars/" + id + ".vrm"; }

// VRM 1.0 humanoid.md lists 15 finger bones per hand; HumanoidBone has them in that order.
std::vector<HumanoidBone> finger_bones() {
  std::vector<HumanoidBone> out;
  for (int b = static_cast<int>(HumanoidBone::leftThumbMetacarpal); b <= static_cast<int>(HumanoidBone::rightLittleDistal); ++b)
    out.push_back(static_cast<HumanoidBone>(b));
  return out;
}

// One finger of one hand: the hand and its three bones, from the hand out.
std::vector<HumanoidBone> chain(bool left, int finger) {
  const int hand = static_cast<int>(left ? HumanoidBone::leftHand : HumanoidBone::rightHand);
  const int first = static_cast<int>(left ? HumanoidBone::leftThumbMetacarpal : HumanoidBone::rightThumbMetacarpal) + 3 * finger;
  return {static_cast<HumanoidBone>(hand), static_cast<HumanoidBone>(first), static_cast<HumanoidBone>(first + 1),
          static_cast<HumanoidBone>(first + 2)};
}

struct SkinnedVertex {
  glm::vec3 rest_m, posed_m;
};

class DefaultAvatarHands : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    model = mesen::avatar::load_avatar(avatar_path(GetParam()));
    rest = mesen::avatar::rest_model_from_node(model);
  }
  glm::vec3 rest_at(HumanoidBone bone) const {
    return glm::vec3(rest[static_cast<std::size_t>(model.humanoid.node(bone))][3]);
  }
  // The skin-coloured vertices of the body mesh (the hands are skin), at rest and posed.
  std::vector<SkinnedVertex> skinned_skin(const mesen::avatar::AvatarPose& pose) const {
    const mesen::avatar::EvaluatedPose evaluated = mesen::avatar::evaluate_pose(model, pose);
    std::vector<SkinnedVertex> out;
    for (const int n : model.node_order) {
      const mesen::avatar::Node& node = model.nodes[static_cast<std::size_t>(n)];
      if (node.mesh < 0 || node.skin < 0 || node.name != GetParam() + "_body") continue;
      for (const mesen::avatar::Primitive& prim : model.meshes[static_cast<std::size_t>(node.mesh)].primitives) {
        if (model.materials[static_cast<std::size_t>(prim.material)].name != "skin") continue;
        const mesen::avatar::FourInfluences inf = mesen::avatar::four_strongest_influences(prim);
        for (std::size_t v = 0; v < prim.positions_m.size(); ++v) {
          glm::vec4 p(0.0F);
          for (int k = 0; k < 4; ++k)
            p += inf.weights[v][k] *
                 (evaluated.model_from_bind[static_cast<std::size_t>(node.skin)][inf.joints[v][k]] * glm::vec4(prim.positions_m[v], 1.0F));
          out.push_back({prim.positions_m[v], glm::vec3(p)});
        }
      }
    }
    EXPECT_FALSE(out.empty()) << "no skin vertices on " << GetParam() << "_body";
    return out;
  }
  mesen::avatar::AvatarModel model;
  std::vector<glm::mat4> rest;
};

TEST_P(DefaultAvatarHands, MapsAllThirtyFingerBonesEachOnItsOwnNodeUnderItsHumanoidParent) {
  const std::vector<HumanoidBone> fingers = finger_bones();
  ASSERT_EQ(fingers.size(), 30U);
  std::set<int> nodes;
  for (const HumanoidBone bone : fingers) {
    ASSERT_TRUE(model.humanoid.has(bone)) << mesen::avatar::bone_name(bone);
    const int node = model.humanoid.node(bone);
    EXPECT_TRUE(nodes.insert(node).second) << mesen::avatar::bone_name(bone) << " shares a node";
    // VRM 1.0's hierarchy: a proximal (or the thumb's metacarpal) hangs on the hand, the rest on
    // the bone before it.
    const auto parent = mesen::avatar::humanoid_parent(bone);
    ASSERT_TRUE(parent.has_value());
    EXPECT_EQ(model.nodes[static_cast<std::size_t>(node)].parent, model.humanoid.node(*parent)) << mesen::avatar::bone_name(bone);
    EXPECT_EQ(model.nodes[static_cast<std::size_t>(node)].rotation, glm::quat(1.0F, 0.0F, 0.0F, 0.0F)) << "rest pose is identity";
  }
}

TEST_P(DefaultAvatarHands, EachFingerChainRunsOutwardFromTheHandInsideTheMitten) {
  const std::vector<SkinnedVertex> skin = skinned_skin({});
  for (const bool left : {true, false}) {
    const float side = left ? 1.0F : -1.0F;
    float mitten_tip_m = 0.0F;  // how far out the skin reaches along the arm
    for (const SkinnedVertex& v : skin) mitten_tip_m = std::max(mitten_tip_m, side * v.rest_m.x);
    std::vector<float> across_m;  // each chain's distal joint, + toward the avatar's front
    for (int finger = 0; finger < 5; ++finger) {
      const std::vector<HumanoidBone> c = chain(left, finger);
      for (std::size_t k = 1; k < c.size(); ++k) {
        const glm::vec3 from = rest_at(c[k - 1]), to = rest_at(c[k]);
        EXPECT_GT(side * (to.x - from.x), 0.004F) << mesen::avatar::bone_name(c[k]) << " is not further out than its parent";
        EXPECT_LT(glm::length(to - from), 0.09F) << mesen::avatar::bone_name(c[k]) << " is longer than the mitten";
      }
      EXPECT_LT(side * rest_at(c[3]).x, mitten_tip_m - 0.005F) << mesen::avatar::bone_name(c[3]) << " lies past the mitten";
      EXPECT_NEAR(rest_at(c[3]).y, rest_at(c[0]).y, 0.02F) << "palm down in the T-pose";
      across_m.push_back(rest_at(c[3]).z);
    }
    // Thumb in front (+z, the palm faces down), then index, middle, ring, little toward the back.
    for (std::size_t k = 1; k < across_m.size(); ++k) EXPECT_GT(across_m[k - 1], across_m[k] + 0.01F) << "finger " << k;
  }
}

TEST_P(DefaultAvatarHands, RotatingLeftIndexProximalBendsTheIndexStripAndLeavesThePalmNearTheWrist) {
  const glm::vec3 wrist = rest_at(HumanoidBone::leftHand), knuckle = rest_at(HumanoidBone::leftIndexProximal);
  const float middle_z = rest_at(HumanoidBone::leftMiddleProximal).z;
  mesen::avatar::AvatarPose pose;
  // −60° about +z takes +x toward −y: the finger curls toward the palm (palm down).
  pose.set_rotation(HumanoidBone::leftIndexProximal, glm::angleAxis(glm::radians(-60.0F), glm::vec3(0.0F, 0.0F, 1.0F)));
  int tip_vertices = 0, palm_vertices = 0;
  float tip_moved_m = 0.0F, tip_dy_m = 0.0F, far_side_moved_m = 0.0F;
  for (const SkinnedVertex& v : skinned_skin(pose)) {
    const float out_m = v.rest_m.x - knuckle.x;  // beyond the knuckle, along the finger
    const float moved_m = glm::length(v.posed_m - v.rest_m);
    // The middle of the index strip (the strips are about 2 cm apart; at their seams a vertex
    // follows both fingers).
    if (out_m > 0.025F && std::abs(v.rest_m.z - knuckle.z) < 0.004F) {
      // A point r out from the joint, turned 60°, moves by the chord 2 r sin 30° = r.
      EXPECT_GT(moved_m, 0.6F * out_m) << "index strip vertex " << out_m << " m out moved only " << moved_m << " m";
      tip_moved_m += moved_m;
      tip_dy_m += v.posed_m.y - v.rest_m.y;
      ++tip_vertices;
    }
    if (v.rest_m.x > wrist.x - 0.01F && v.rest_m.x < wrist.x + 0.03F) {
      EXPECT_LT(moved_m, 1e-4F) << "palm vertex near the wrist moved";
      ++palm_vertices;
    }
    // The ring and little fingers' side of the mitten (behind the middle finger) stays.
    if (v.rest_m.x > wrist.x && v.rest_m.z < middle_z - 0.01F) far_side_moved_m = std::max(far_side_moved_m, moved_m);
  }
  ASSERT_GT(tip_vertices, 5);
  ASSERT_GT(palm_vertices, 20);
  EXPECT_GT(tip_moved_m / static_cast<float>(tip_vertices), 0.02F);
  EXPECT_LT(tip_dy_m, 0.0F) << "the finger curls down, toward the palm";
  EXPECT_LT(far_side_moved_m, 0.002F);
}

TEST_P(DefaultAvatarHands, AngryAndSadArePresetsWhoseBindsMoveFaceVertices) {
  for (const char* name : {"angry", "sad"}) {
    const int e = model.find_expression(name);
    ASSERT_GE(e, 0) << name;
    const mesen::avatar::Expression& expression = model.expressions[static_cast<std::size_t>(e)];
    EXPECT_TRUE(expression.is_preset) << name;
    EXPECT_FALSE(expression.is_binary) << name;
    // Like happy, they own the face: blinking and visemes blend into them.
    EXPECT_EQ(expression.override_blink, mesen::avatar::ExpressionOverride::blend) << name;
    EXPECT_EQ(expression.override_mouth, mesen::avatar::ExpressionOverride::blend) << name;
    ASSERT_GE(expression.morph_target_binds.size(), 2U) << name;
    std::set<std::string> meshes;
    for (const mesen::avatar::MorphTargetBind& bind : expression.morph_target_binds) {
      const mesen::avatar::Node& node = model.nodes.at(static_cast<std::size_t>(bind.node));
      ASSERT_GE(node.mesh, 0);
      float largest_m = 0.0F;
      for (const mesen::avatar::Primitive& prim : model.meshes[static_cast<std::size_t>(node.mesh)].primitives)
        for (const glm::vec3& d : prim.morph_targets.at(static_cast<std::size_t>(bind.index)).position_deltas_m)
          largest_m = std::max(largest_m, glm::length(d));
      EXPECT_GT(largest_m, 0.001F) << name << " binds a target that barely moves";
      meshes.insert(node.name);
    }
    EXPECT_TRUE(meshes.count(GetParam() + "_eyelids")) << name << " moves no brow";
    EXPECT_TRUE(meshes.count(GetParam() + "_mouth")) << name << " moves no mouth";
  }
}

// The brows' inner ends (nearest the nose): down for anger, up for sadness (the brow targets are
// the first bind on the eyelids mesh).
TEST_P(DefaultAvatarHands, AngerLowersAndSadnessRaisesTheBrowsInnerEnds) {
  for (const auto& [name, sign] : {std::pair{"angry", -1.0F}, std::pair{"sad", 1.0F}}) {
    const mesen::avatar::Expression& expression = model.expressions[static_cast<std::size_t>(model.find_expression(name))];
    const mesen::avatar::MorphTargetBind& brows = expression.morph_target_binds.at(0);
    const mesen::avatar::Node& node = model.nodes[static_cast<std::size_t>(brows.node)];
    ASSERT_EQ(node.name, GetParam() + "_eyelids") << name;
    const mesen::avatar::Mesh& mesh = model.meshes[static_cast<std::size_t>(node.mesh)];
    int inner = 0;
    for (const mesen::avatar::Primitive& prim : mesh.primitives) {
      if (model.materials[static_cast<std::size_t>(prim.material)].name != "hair") continue;  // the brows
      float innermost_m = 1.0F;
      for (const glm::vec3& p : prim.positions_m) innermost_m = std::min(innermost_m, std::abs(p.x));
      const std::vector<glm::vec3>& d = prim.morph_targets.at(static_cast<std::size_t>(brows.index)).position_deltas_m;
      for (std::size_t v = 0; v < prim.positions_m.size(); ++v) {
        if (std::abs(prim.positions_m[v].x) > innermost_m + 0.002F) continue;
        EXPECT_GT(sign * d[v].y, 0.003F) << name << ": inner brow vertex moves " << d[v].y << " m in y";
        ++inner;
      }
    }
    EXPECT_GE(inner, 4) << name;
  }
}

INSTANTIATE_TEST_SUITE_P(HostAndGuest, DefaultAvatarHands, ::testing::Values("host", "guest"));

}  // namespace
