// Two-bone IK by the law of cosines: the root-to-target distance fixes the angle at the root;
// the pole fixes the plane. Used for arms reaching tracked hands (later issues).
#include "mesen/avatar/two_bone_ik.hpp"

#include <algorithm>
#include <cmath>

namespace mesen::avatar {
namespace {

// The shortest rotation taking direction a to direction b (both non-zero).
glm::quat rotation_between(const glm::vec3& a, const glm::vec3& b) {
  const glm::vec3 u = glm::normalize(a), v = glm::normalize(b);
  const float d = glm::dot(u, v);
  if (d > 0.999999f) return {1.0f, 0.0f, 0.0f, 0.0f};
  if (d < -0.999999f) {  // opposite: any axis at right angles
    glm::vec3 axis = glm::cross(glm::vec3(1.0f, 0.0f, 0.0f), u);
    if (glm::length(axis) < 1e-4f) axis = glm::cross(glm::vec3(0.0f, 1.0f, 0.0f), u);
    return glm::angleAxis(glm::pi<float>(), glm::normalize(axis));
  }
  return glm::normalize(glm::quat(1.0f + d, glm::cross(u, v)));
}

}  // namespace

TwoBoneIkResult solve_two_bone_ik(const TwoBoneChain& chain, const glm::vec3& target_m, const glm::vec3& pole_m) {
  TwoBoneIkResult r;
  const float a = glm::length(chain.mid_m - chain.root_m);  // upper bone
  const float b = glm::length(chain.end_m - chain.mid_m);   // lower bone
  glm::vec3 to_target = target_m - chain.root_m;
  float c = glm::length(to_target);
  if (a < 1e-6f || b < 1e-6f) {  // degenerate chain: nothing to solve
    r.mid_m = chain.mid_m;
    r.end_m = chain.end_m;
    return r;
  }
  if (c < 1e-6f) to_target = chain.end_m - chain.root_m, c = 0.0f;
  const glm::vec3 dir = glm::length(to_target) > 1e-6f ? glm::normalize(to_target) : glm::vec3(0.0f, -1.0f, 0.0f);

  // Bend direction: the pole's offset from the root-target line, or the current bend when the
  // pole lies on that line.
  glm::vec3 bend = (pole_m - chain.root_m) - glm::dot(pole_m - chain.root_m, dir) * dir;
  if (glm::length(bend) < 1e-6f) bend = (chain.mid_m - chain.root_m) - glm::dot(chain.mid_m - chain.root_m, dir) * dir;
  if (glm::length(bend) < 1e-6f) bend = glm::cross(dir, glm::vec3(1.0f, 0.0f, 0.0f));
  if (glm::length(bend) < 1e-6f) bend = glm::cross(dir, glm::vec3(0.0f, 0.0f, 1.0f));
  bend = glm::normalize(bend);

  const float reach_min = std::fabs(a - b), reach_max = a + b;
  r.reached = c >= reach_min && c <= reach_max;
  const float d = std::clamp(c, reach_min, reach_max);
  const float cos_root = std::clamp((a * a + d * d - b * b) / (2.0f * a * d > 0.0f ? 2.0f * a * d : 1.0f), -1.0f, 1.0f);
  const float root_angle = std::acos(cos_root);
  r.mid_m = chain.root_m + a * (std::cos(root_angle) * dir + std::sin(root_angle) * bend);
  r.end_m = chain.root_m + d * dir;

  r.root_delta = rotation_between(chain.mid_m - chain.root_m, r.mid_m - chain.root_m);
  const glm::vec3 lower_after_root = r.root_delta * (chain.end_m - chain.mid_m);
  r.mid_delta = rotation_between(lower_after_root, r.end_m - r.mid_m);
  return r;
}

}  // namespace mesen::avatar
