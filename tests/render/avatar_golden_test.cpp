// The test avatar (test_avatar.hpp) on lavapipe against golden images: at rest, and posed with a
// morph among the rigid scene meshes with MSAA; and the same bytes frame after frame while
// poses change (buffers grow, frames in flight).
#include "golden_image.hpp"
#include "mesen/render/shapes.hpp"
#include "test_avatar.hpp"
#include "test_scenes.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>

namespace mesen::render::test {
namespace {

constexpr uint32_t width_px = 320;
constexpr uint32_t height_px = 240;

class AvatarGolden : public RenderTest {
 protected:
  void SetUp() override {
    RenderTest::SetUp();
    handle = renderer->add_avatar(load_test_avatar());
  }
  Scene scene_with(const avatar::AvatarPose& pose) const {
    Scene scene;
    scene.meshes.push_back(make_ground_plane(4.0f));
    scene.meshes.push_back(make_box(glm::vec3(0.3f)));
    scene.materials = {{glm::vec4(0.4f, 0.4f, 0.45f, 1.0f)}, {glm::vec4(0.2f, 0.5f, 0.8f, 1.0f)}};
    scene.instances = {{0, 0, glm::mat4(1.0f)}, {1, 1, glm::translate(glm::mat4(1.0f), {-0.35f, 1.3f, -0.3f})}};
    scene.avatars.push_back({handle, pose});
    scene.light.direction_world = glm::normalize(glm::vec3(-1.0f, -2.0f, -1.5f));
    scene.light.color = glm::vec3(0.9f);
    scene.light.ambient = glm::vec3(0.2f);
    scene.clear_color = glm::vec4(0.05f, 0.05f, 0.08f, 1.0f);
    return scene;
  }
  static View view() {
    View v;
    v.world_from_view = look_at({0.6f, 1.8f, 1.6f}, {0.25f, 1.5f, 0.0f});
    v.fov = symmetric_fov(glm::radians(40.0f), float(width_px) / float(height_px));
    return v;
  }
  static avatar::AvatarPose posed() {
    avatar::AvatarPose pose;
    pose.set_rotation(avatar::HumanoidBone::leftLowerArm, glm::angleAxis(glm::radians(60.0f), glm::vec3(0, 0, 1)));
    pose.set_rotation(avatar::HumanoidBone::head, glm::angleAxis(glm::radians(20.0f), glm::vec3(0, 1, 0)));
    pose.expression_weights["aa"] = 0.6f;
    return pose;
  }
  uint32_t handle = 0;
};

TEST_F(AvatarGolden, TestAvatarAtRest) {
  EXPECT_TRUE(matches_golden("avatar_rest", render(scene_with({}), view(), width_px, height_px)));
}

TEST_F(AvatarGolden, TestAvatarPosedAmongBoxesWithMsaa) {
  EXPECT_TRUE(matches_golden("avatar_posed_msaa4",
                             render(scene_with(posed()), view(), width_px, height_px, VK_SAMPLE_COUNT_4_BIT)));
}

TEST_F(AvatarGolden, ReproducibleWhilePosesChange) {
  OffscreenTarget target(*device, {width_px, height_px, VK_SAMPLE_COUNT_1_BIT});
  const ViewTarget vt{view(), &target};
  renderer->set_scene(scene_with(posed()));
  RgbaImage first;
  for (int frame = 0; frame < 5; ++frame) {
    // Odd frames: three instances at rest (more joints and materials: the frame's buffers grow);
    // even frames: the posed one, whose picture must come back byte for byte.
    std::vector<AvatarInstance> avatars = {{handle, posed()}};
    if (frame % 2 == 1)
      for (const float x : {-1.0f, 1.0f, 2.0f}) {
        avatar::AvatarPose p;
        p.world_from_model = glm::translate(glm::mat4(1.0f), {x, 0.0f, -1.0f});
        avatars.push_back({handle, p});
      }
    ASSERT_TRUE(renderer->set_avatars(avatars)) << renderer->last_error();
    ASSERT_EQ(renderer->render({&vt, 1}), VK_SUCCESS) << renderer->last_error();
    ASSERT_EQ(renderer->finish(), VK_SUCCESS) << renderer->last_error();
    if (frame % 2 == 1) continue;
    const RgbaImage image = read_rgba8(*device, target);
    if (frame == 0)
      first = image;
    else
      EXPECT_EQ(image.rgba, first.rgba) << "frame " << frame;
  }
}

}  // namespace
}  // namespace mesen::render::test
