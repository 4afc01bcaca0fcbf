// Two-bone IK (shoulder-elbow-wrist, hip-knee-ankle) in closed form, with a pole that picks the
// plane the middle joint bends in. Positions in one frame (any), metres.
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace mesen::avatar {

struct TwoBoneChain {
  glm::vec3 root_m;  // shoulder
  glm::vec3 mid_m;   // elbow
  glm::vec3 end_m;   // wrist
};

struct TwoBoneIkResult {
  // Rotations to apply, in the chain's frame, to the root bone (about root_m) and then the mid
  // bone (about the new mid_m): new_mid = root + root_delta*(mid-root), and so on.
  glm::quat root_delta{1.0f, 0.0f, 0.0f, 0.0f};
  glm::quat mid_delta{1.0f, 0.0f, 0.0f, 0.0f};
  glm::vec3 mid_m{0.0f};  // where the joints end up
  glm::vec3 end_m{0.0f};
  bool reached = false;  // false: the target was out of reach (or too close) and the chain points at it
};

// The middle joint bends toward `pole_m` (an elbow's pole is behind and below it). Bone lengths
// are kept; a target farther than their sum is pointed at with the chain straight.
TwoBoneIkResult solve_two_bone_ik(const TwoBoneChain& chain, const glm::vec3& target_m, const glm::vec3& pole_m);

}  // namespace mesen::avatar
