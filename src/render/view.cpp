// Projection and view transforms (view.hpp).
#include "mesen/render/view.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace mesen::render {

glm::mat4 clip_from_view(const Fov& fov, float near_m, float far_m) {
  // The view's point (x, y, z), z < 0, lands at x/−z between tan(left) and tan(right); map that
  // to −1..1, flip y for Vulkan (y down), and depth −near → 0, −far → 1 (w = −z). As OpenXR's
  // XrMatrix4x4f_CreateProjectionFov for Vulkan, written out.
  const float l = std::tan(fov.angle_left_rad);
  const float r = std::tan(fov.angle_right_rad);
  const float u = std::tan(fov.angle_up_rad);
  const float d = std::tan(fov.angle_down_rad);
  glm::mat4 m(0.0f);  // m[column][row]
  m[0][0] = 2.0f / (r - l);
  m[2][0] = (r + l) / (r - l);
  m[1][1] = -2.0f / (u - d);
  m[2][1] = -(u + d) / (u - d);
  m[2][2] = far_m / (near_m - far_m);
  m[3][2] = near_m * far_m / (near_m - far_m);
  m[2][3] = -1.0f;
  return m;
}

glm::mat4 view_from_world(const Pose& world_from_view) {
  const glm::mat4 world_from_view_m =
      glm::translate(glm::mat4(1.0f), world_from_view.position_m) * glm::mat4_cast(world_from_view.orientation);
  return glm::inverse(world_from_view_m);
}

Fov symmetric_fov(float vertical_fov_rad, float aspect_width_over_height) {
  const float half_v = 0.5f * vertical_fov_rad;
  const float half_h = std::atan(std::tan(half_v) * aspect_width_over_height);
  return {-half_h, half_h, half_v, -half_v};
}

Pose look_at(const glm::vec3& eye_m, const glm::vec3& target_m) {
  // glm::lookAtRH builds view_from_world for a −Z-forward, +Y-up camera; its inverse's rotation
  // is the pose's orientation.
  const glm::mat4 view_from_world_m = glm::lookAtRH(eye_m, target_m, glm::vec3(0.0f, 1.0f, 0.0f));
  Pose pose;
  pose.position_m = eye_m;
  pose.orientation = glm::quat_cast(glm::transpose(glm::mat3(view_from_world_m)));
  return pose;
}

}  // namespace mesen::render
