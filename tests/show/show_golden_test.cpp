// The talk show against golden images on lavapipe: the bundled set with both bundled avatars
// from each of the set's broadcast cameras (384×216, 4× MSAA), and seat a's performer's stereo
// view of the guest (two 192×192 eyes side by side, the performer's own avatar left out as the
// participant client will leave it out), and seat a's close-up 5 s into the bundled
// conversation (it speaks, its head and eyes averted as a speaker's); the cameras at both quality
// levels. What they show is checked by pixels in
// show_render_test.cpp; these catch any unintended change of the picture.
#include "bundled_show_models.hpp"
#include "golden_image.hpp"
#include "mesen/render/device.hpp"
#include "mesen/render/offscreen_target.hpp"
#include "mesen/render/renderer.hpp"
#include "mesen/render/view.hpp"
#include "lavapipe_device.hpp"
#include "showrender/show_scene.hpp"

#include <gtest/gtest.h>

#include <array>
#include <memory>

namespace mesen::app {
namespace {

class ShowGolden : public ::testing::Test {
 protected:
  void SetUp() override {
    device = show::test::lavapipe_device("show_golden_tests");
    renderer = std::make_unique<render::Renderer>(*device);
    scene = upload_show(*renderer, *models, seated_poses(*models, {}));
  }
  void TearDown() override {
    renderer.reset();
    std::string all;
    for (const std::string& m : device->validation_messages()) all += "\n  " + m;
    EXPECT_TRUE(device->validation_messages().empty()) << "validation messages:" << all;
  }
  // A bone of avatar k, seated, in the world.
  glm::vec3 bone_world(size_t k, avatar::HumanoidBone bone) const {
    const avatar::AvatarModel& model = models->avatars[k];
    const avatar::AvatarPose pose = seated_poses(*models, {})[k];
    const avatar::EvaluatedPose evaluated = avatar::evaluate_pose(model, pose);
    return glm::vec3(pose.world_from_model * evaluated.model_from_node[size_t(model.humanoid.node(bone))][3]);
  }

  const ShowModels* models = &show::test::bundled_show_models();
  std::unique_ptr<render::Device> device;
  std::unique_ptr<render::Renderer> renderer;
  render::Scene scene;
};

class ShowCameraGolden : public ShowGolden, public ::testing::WithParamInterface<const char*> {};

TEST_P(ShowCameraGolden, TheSetWithBothAvatarsMatchesItsGolden) {
  constexpr uint32_t w = 384, h = 216;
  const render::View view = broadcast::preset_view(broadcast::find_preset(models->cameras, GetParam()), float(w) / float(h));
  renderer->set_scene(scene);
  const render::OffscreenTarget target(*device, {w, h, VK_SAMPLE_COUNT_4_BIT});
  const render::ViewTarget vt{view, &target};
  ASSERT_EQ(renderer->render({&vt, 1}), VK_SUCCESS) << renderer->last_error();
  ASSERT_EQ(renderer->finish(), VK_SUCCESS) << renderer->last_error();
  std::string name = std::string("show_") + GetParam();
  for (char& c : name)
    if (c == '-') c = '_';
  EXPECT_TRUE(render::test::matches_golden(name, render::read_rgba8(*device, target)));
}

// The same at quality fast (quality.hpp: one sample, a 1024² shadow map, one shadow tap).
TEST_P(ShowCameraGolden, TheSetWithBothAvatarsAtQualityFastMatchesItsGolden) {
  constexpr uint32_t w = 384, h = 216;
  const render::View view = broadcast::preset_view(broadcast::find_preset(models->cameras, GetParam()), float(w) / float(h));
  render::Renderer fast(*device, render::Quality::fast);
  fast.set_scene(upload_show(fast, *models, seated_poses(*models, {})));
  const render::OffscreenTarget target(*device, {w, h, render::quality_settings(render::Quality::fast).samples});
  const render::ViewTarget vt{view, &target};
  ASSERT_EQ(fast.render({&vt, 1}), VK_SUCCESS) << fast.last_error();
  ASSERT_EQ(fast.finish(), VK_SUCCESS) << fast.last_error();
  std::string name = std::string("show_") + GetParam() + "_fast";
  for (char& c : name)
    if (c == '-') c = '_';
  EXPECT_TRUE(render::test::matches_golden(name, render::read_rgba8(*device, target)));
}

INSTANTIATE_TEST_SUITE_P(BroadcastPresets, ShowCameraGolden, ::testing::Values("wide", "twoshot", "closeup-a", "closeup-b"),
                         [](const ::testing::TestParamInfo<const char*>& param) {
                           std::string name = param.param;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

TEST_F(ShowGolden, SeatAsCloseUpInTheConversationMatchesItsGolden) {
  constexpr uint32_t w = 384, h = 216;
  PoseOptions at;
  at.moment = ShowMoment{5.0};
  render::Renderer moment_renderer(*device);
  moment_renderer.set_scene(upload_show(moment_renderer, *models, seated_poses(*models, at)));
  const render::View view = broadcast::preset_view(broadcast::find_preset(models->cameras, "closeup-a"), float(w) / float(h));
  const render::OffscreenTarget target(*device, {w, h, VK_SAMPLE_COUNT_4_BIT});
  const render::ViewTarget vt{view, &target};
  ASSERT_EQ(moment_renderer.render({&vt, 1}), VK_SUCCESS) << moment_renderer.last_error();
  ASSERT_EQ(moment_renderer.finish(), VK_SUCCESS) << moment_renderer.last_error();
  EXPECT_TRUE(render::test::matches_golden("show_closeup_a_at_5s", render::read_rgba8(*device, target)));
}

TEST_F(ShowGolden, SeatAsStereoViewOfTheGuestMatchesItsGolden) {
  constexpr uint32_t side_px = 192;
  constexpr float ipd_m = 0.064f;
  // Seat a's eyes, from the host's eye bones, looking at the guest's head; the host's own avatar
  // (scene instance 1) is not drawn: it would fill the view from inside its own head.
  const glm::vec3 eyes = 0.5f * (bone_world(0, avatar::HumanoidBone::leftEye) + bone_world(0, avatar::HumanoidBone::rightEye));
  const glm::vec3 guest = bone_world(1, avatar::HumanoidBone::head);
  const render::Pose centre = render::look_at(eyes, guest);
  const glm::vec3 right = centre.orientation * glm::vec3(1.0f, 0.0f, 0.0f);
  std::array<render::View, 2> views;
  for (int e = 0; e < 2; ++e) {
    const glm::vec3 offset = (e == 0 ? -0.5f : 0.5f) * ipd_m * right;
    views[size_t(e)].world_from_view = render::Pose{eyes + offset, centre.orientation};  // parallel eyes, as a headset's
    views[size_t(e)].fov = render::symmetric_fov(glm::radians(90.0f), 1.0f);
  }
  scene.avatars.erase(scene.avatars.begin() + 1);
  renderer->set_scene(scene);
  render::OffscreenTarget stereo(*device, {side_px, side_px, VK_SAMPLE_COUNT_4_BIT, 2});
  ASSERT_EQ(renderer->render_stereo(views[0], views[1], stereo), VK_SUCCESS) << renderer->last_error();
  ASSERT_EQ(renderer->finish(), VK_SUCCESS) << renderer->last_error();
  EXPECT_TRUE(render::test::matches_golden("show_seat_a_stereo", render::read_rgba8(*device, stereo)));
}

}  // namespace
}  // namespace mesen::app
