// AvatarPose → what the renderer draws: node transforms, skinning matrices per skin and morph
// weights per mesh instance, with expressions (binary, overrides) and lookAt applied.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "mesen/avatar/model.hpp"

namespace mesen::avatar {

struct LookAngles {
  float yaw_deg = 0.0f;    // + toward the head's +X (the avatar's left)
  float pitch_deg = 0.0f;  // + up
};

// DESIGN.md's AvatarPose. Bone rotations are "normalised" (as three-vrm's normalised humanoid):
// the rest pose is identity for every bone, and a rotation is about the axes of the model frame
// (+Y up, +Z the avatar's forward) as carried by the parent bone, whatever the file's own bone
// axes are. So `rotate head by 20° about +Y` turns any avatar's head to its left.
struct AvatarPose {
  glm::mat4 world_from_model{1.0f};
  std::array<std::optional<glm::quat>, kHumanoidBoneCount> bone_rotations{};
  std::map<std::string, float, std::less<>> expression_weights;  // by name, 0…1
  std::optional<LookAngles> look;  // eyes relative to the head; nullopt: eyes at rest

  void set_rotation(HumanoidBone bone, const glm::quat& q) { bone_rotations[static_cast<int>(bone)] = q; }
};

struct MaterialColors {  // a material's colours after the expressions' colour binds
  glm::vec4 color;
  glm::vec3 emission_color, shade_color, matcap_color, rim_color, outline_color;
};

struct EvaluatedPose {
  std::vector<glm::mat4> model_from_node;  // every node
  // [skin][joint] = model_from_joint * joint_from_bind: a skinned vertex's model position is
  // Σ weight × this × bind position (glTF 2.0 §3.7.3; the mesh node's own transform is unused).
  std::vector<std::vector<glm::mat4>> model_from_bind;
  std::vector<std::vector<float>> morph_weights_by_node;  // empty for nodes without a mesh
  std::vector<float> expression_weights;                  // by expression, as applied
  std::vector<MaterialColors> material_colors;            // by material
};

EvaluatedPose evaluate_pose(const AvatarModel& model, const AvatarPose& pose);

// What evaluate_pose works in, kept between calls.
struct PoseScratch {
  std::vector<glm::quat> rest_rotation, local_rotation;  // by node
  std::vector<MaterialColors> base_colors;               // by material
};
// The same into out, reusing out's and scratch's storage: once they have grown to a model's
// size, a frame's evaluation allocates nothing (the renderer poses every avatar every frame).
void evaluate_pose(const AvatarModel& model, const AvatarPose& pose, EvaluatedPose& out, PoseScratch& scratch);

// The rest pose's model_from_node (no pose, no expressions).
std::vector<glm::mat4> rest_model_from_node(const AvatarModel& model);

// The eye bones' normalised rotations for a look (bone-type lookAt with its range maps, left
// and right eyes mapped with their own inner/outer maps). Returns {left, right}.
std::array<glm::quat, 2> eye_rotations(const LookAt& look_at, const LookAngles& look);
// The lookUp/Down/Left/Right weights for a look (expression-type lookAt).
std::map<std::string, float, std::less<>> look_at_expression_weights(const LookAt& look_at, const LookAngles& look);

}  // namespace mesen::avatar

namespace mesen::avatar {

// A primitive's influences folded to the four strongest per vertex, weights renormalised to sum
// 1 (for a shader with one JOINTS/WEIGHTS pair). Empty when the primitive is not skinned.
struct FourInfluences {
  std::vector<glm::u16vec4> joints;
  std::vector<glm::vec4> weights;
};
FourInfluences four_strongest_influences(const Primitive& prim);

}  // namespace mesen::avatar
