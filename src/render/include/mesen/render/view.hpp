// Where a picture is taken from (DESIGN.md's View): a pose in the world and an asymmetric field
// of view as OpenXR gives for each eye (XrFovf), into one layer of a target.
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <cstdint>

namespace mesen::render {

// The view's frame in the world: it looks down its −Z with +Y up and +X right (glTF cameras).
struct Pose {
  glm::vec3 position_m{0.0f};
  glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f};  // w, x, y, z
};

// Angles of the four edges from the view's −Z axis, as XrFovf: left and down are negative.
struct Fov {
  float angle_left_rad = -0.5f;
  float angle_right_rad = 0.5f;
  float angle_up_rad = 0.5f;
  float angle_down_rad = -0.5f;
};

struct View {
  Pose world_from_view;
  Fov fov;
  float near_m = 0.05f;
  float far_m = 100.0f;
  uint32_t target_layer = 0;  // for layered (multiview) targets; 0 for plain ones
};

// Vulkan clip space (x right, y down, depth 0 at near_m to 1 at far_m) from the view's frame.
glm::mat4 clip_from_view(const Fov& fov, float near_m, float far_m);
glm::mat4 view_from_world(const Pose& world_from_view);
// A symmetric field of view with this vertical angle, widened for width/height.
Fov symmetric_fov(float vertical_fov_rad, float aspect_width_over_height);
// A pose at eye_m whose −Z points at target_m, +Y as near world +Y as it can be.
Pose look_at(const glm::vec3& eye_m, const glm::vec3& target_m);

}  // namespace mesen::render
