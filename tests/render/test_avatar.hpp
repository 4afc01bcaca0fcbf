// A small VRM 1.0 avatar written in code for the render tests (with tests/avatar's GltfBuilder),
// every number here so the tests can work out by hand where things must appear:
// - the left arm: a 12-sided tube of radius arm_radius_m along +X at y = 1.5 m from the upper
//   arm (x = 0.2) over the elbow (x = 0.45) to the hand (x = 0.7), skinned with a 300-joint skin
//   (298 dummies on the hips, then upper and lower arm: joint indices past 256), MToon material
//   with a world-space outline;
// - the face: a 0.2 × 0.2 × 0.1 m box on the head (rigid, centre (0, 1.6, 0)), with a small mouth
//   box that morph target 0 ("aa") moves mouth_drop_m down; a plain glTF (PBR) material.
#pragma once

#include "mesen/avatar/model.hpp"

#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace mesen::render::test {

inline constexpr float arm_y_m = 1.5f;
inline constexpr float arm_radius_m = 0.04f;
inline constexpr float shoulder_x_m = 0.2f;
inline constexpr float elbow_x_m = 0.45f;
inline constexpr float hand_x_m = 0.7f;
inline constexpr float outline_width_m = 0.015f;
inline const glm::vec3 arm_lit_color{0.8f, 0.15f, 0.1f};   // MToon baseColorFactor (linear)
inline const glm::vec3 arm_shade_color{0.1f, 0.05f, 0.3f};  // shadeColorFactor
inline const glm::vec3 arm_outline_color{0.0f, 1.0f, 0.0f};  // outline lighting mix 0: as it is
inline const glm::vec3 face_color{0.9f, 0.8f, 0.2f};
inline const glm::vec3 head_m{0.0f, 1.6f, 0.0f};
inline const glm::vec3 mouth_centre_m{0.0f, 1.54f, 0.06f};  // the mouth box's centre at rest
inline const glm::vec3 mouth_size_m{0.06f, 0.03f, 0.02f};
inline constexpr float mouth_drop_m = 0.15f;

std::vector<uint8_t> test_avatar_vrm();
avatar::AvatarModel load_test_avatar();

}  // namespace mesen::render::test
