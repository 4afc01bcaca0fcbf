// The two bundled avatars (assets/avatars/host.vrm and guest.vrm, made by tools/asset_generator)
// against golden images: each from the front and from its left side, head to chest, neutral,
// blinking, saying "aa" and looking to its left through the lookAt (the eye bones). 16 goldens,
// 192×256 with 4× MSAA. What the pictures must show is checked by pixels elsewhere
// (host_avatar_test.cpp: blink hides the pupils, the pupils go where the eye bones take them);
// these catch any unintended change in how an avatar looks.
#include "golden_image.hpp"
#include "mesen/avatar/load.hpp"
#include "mesen/avatar/pose.hpp"
#include "test_scenes.hpp"

#include <gtest/gtest.h>

#include <string>
#include <tuple>

namespace mesen::render::test {
namespace {

constexpr uint32_t width_px = 192;
constexpr uint32_t height_px = 256;

enum class Side { front, left };
enum class Face { neutral, blink, aa, look_left };

std::string name_of(Side side) { return side == Side::front ? "front" : "side"; }
std::string name_of(Face face) {
  switch (face) {
    case Face::neutral: return "neutral";
    case Face::blink: return "blink";
    case Face::aa: return "aa";
    case Face::look_left: return "look_left";
  }
  return "?";
}

avatar::AvatarPose pose_for(Face face) {
  avatar::AvatarPose pose;
  if (face == Face::blink) pose.expression_weights["blink"] = 1.0f;
  if (face == Face::aa) pose.expression_weights["aa"] = 1.0f;
  if (face == Face::look_left) pose.look = avatar::LookAngles{25.0f, 0.0f};  // toward the avatar's +X
  return pose;
}

using Case = std::tuple<std::string, Side, Face>;

class DefaultAvatarGolden : public RenderTest, public ::testing::WithParamInterface<Case> {};

TEST_P(DefaultAvatarGolden, MatchesItsGolden) {
  const auto& [avatar_name, side, face] = GetParam();
  const avatar::AvatarModel model = avatar::load_avatar(std::string(MESEN_ASSETS_DIR) + "/avatars/" + avatar_name + ".vrm");
  const uint32_t handle = renderer->add_avatar(model);

  // Framed on the head bone (the base of the skull), whatever the avatar's height: head and chest.
  const int head = model.humanoid.node(avatar::HumanoidBone::head);
  ASSERT_GE(head, 0);
  const glm::vec3 head_m(avatar::rest_model_from_node(model)[static_cast<size_t>(head)][3]);
  const glm::vec3 target_m = head_m - glm::vec3(0.0f, 0.04f, 0.0f);
  // VRM 1.0 avatars face +Z; their left is +X.
  const glm::vec3 from_m = side == Side::front ? glm::vec3(0.0f, 0.0f, 1.6f) : glm::vec3(1.6f, 0.0f, 0.0f);
  View view;
  view.world_from_view = look_at(target_m + from_m, target_m);
  view.fov = symmetric_fov(glm::radians(26.0f), float(width_px) / float(height_px));

  Scene scene;
  scene.avatars.push_back({handle, pose_for(face)});
  scene.light.direction_world = glm::normalize(glm::vec3(-0.4f, -0.6f, -1.0f));  // from the front, above, its left
  scene.light.color = glm::vec3(1.0f);
  scene.light.ambient = glm::vec3(0.3f);
  scene.clear_color = glm::vec4(0.05f, 0.05f, 0.08f, 1.0f);

  const std::string golden = avatar_name + "_" + name_of(side) + "_" + name_of(face);
  EXPECT_TRUE(matches_golden(golden, render(scene, view, width_px, height_px, VK_SAMPLE_COUNT_4_BIT)));
}

INSTANTIATE_TEST_SUITE_P(
    BundledAvatars, DefaultAvatarGolden,
    ::testing::Combine(::testing::Values("host", "guest"), ::testing::Values(Side::front, Side::left),
                       ::testing::Values(Face::neutral, Face::blink, Face::aa, Face::look_left)),
    [](const ::testing::TestParamInfo<Case>& param) {
      return std::get<0>(param.param) + "_" + name_of(std::get<1>(param.param)) + "_" + name_of(std::get<2>(param.param));
    });

}  // namespace
}  // namespace mesen::render::test
