// The avatars' rest pose (VRM 1.0: T-pose, facing +Z, feet on y = 0, every node rotation the
// identity) as joint positions in the model frame, and the humanoid bones built on them.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "character.hpp"

namespace mesen::assets {

// Where the body's joints and a few surface points sit, derived from the spec. The body's
// shapes are built around these, so skin and skeleton always agree.
struct Landmarks {
  float s = 1.0F;  // spec scale
  float head_radius_m = 0.135F;
  glm::vec3 hips_m, spine_m, chest_m, upper_chest_m, neck_m, head_m, head_top_m;
  glm::vec3 head_center_m;
  glm::vec3 head_radii_m;  // the skull ellipsoid
  float eye_radius_m = 0.023F;
  glm::vec3 left_eye_m;  // eyeball centre; the right eye mirrors x
  float mouth_y_m = 0.0F;
  float shoulder_y_m = 0.0F;
  float shoulder_joint_x_m = 0.0F, upper_arm_x_m = 0.0F, elbow_x_m = 0.0F, wrist_x_m = 0.0F, hand_tip_x_m = 0.0F;
  float leg_x_m = 0.0F, hip_joint_y_m = 0.0F, knee_y_m = 0.0F, ankle_y_m = 0.0F;
  float toes_z_m = 0.0F, toe_tip_z_m = 0.0F, heel_z_m = 0.0F;
  float neck_cut_y_m = 0.0F;  // where the finer head mesh meets the body mesh
};

Landmarks make_landmarks(const CharacterSpec& spec);

// The mitten hand at scale 1, in metres from the wrist joint, for the left hand (+x toward the
// fingertips, +z the thumb's side, palm down in the T-pose; the right hand mirrors x).
// body_shape.cpp builds the mitten from these and make_skeleton lays the finger bones in it.
struct MittenShape {
  glm::vec3 palm_center_m{0.065F, -0.002F, 0.0F};
  glm::vec3 palm_radii_m{0.062F, 0.024F, 0.046F};
  glm::vec3 thumb_base_m{0.03F, -0.006F, 0.03F};
  glm::vec3 thumb_tip_m{0.075F, -0.01F, 0.066F};
  float thumb_base_radius_m = 0.016F, thumb_tip_radius_m = 0.012F;
};
inline const MittenShape kMitten;

struct Bone {
  std::string name;  // the VRM 1.0 humanBones key, also the node's name
  int parent = -1;
  glm::vec3 joint_m{0.0F};  // rest position in the model frame
  glm::vec3 tail_m{0.0F};   // far end of the segment the skin follows
};

struct Skeleton {
  std::vector<Bone> bones;  // parents before children
  int index(std::string_view name) const;  // throws std::out_of_range for an unknown name
};

// The 24 body bones, then VRM 1.0's 30 finger bones (left hand, right hand: thumbMetacarpal,
// thumbProximal, thumbDistal, then index, middle, ring, little: Proximal, Intermediate, Distal).
Skeleton make_skeleton(const Landmarks& lm);

}  // namespace mesen::assets
