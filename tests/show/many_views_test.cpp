// One prepared world, many views (issue 10): the show posed, skinned and shadowed once and drawn
// from three cameras in one frame equals three frames drawing one camera each, byte for byte, at
// both quality levels.
#include "bundled_show_models.hpp"
#include "lavapipe_device.hpp"
#include "mesen/render/offscreen_target.hpp"
#include "mesen/render/renderer.hpp"
#include "showrender/show_scene.hpp"

#include <gtest/gtest.h>

#include <array>
#include <memory>

namespace mesen::app {
namespace {

class ManyViews : public ::testing::TestWithParam<render::Quality> {
 protected:
  const ShowModels* models = &show::test::bundled_show_models();
};

TEST_P(ManyViews, ThreeCamerasInOneFrameEqualThreeFramesOfOne) {
  const auto device = show::test::lavapipe_device("many_views_test");
  render::Renderer renderer(*device, GetParam());
  const render::Scene scene = upload_show(renderer, *models, seated_poses(*models, {}));
  renderer.set_scene(scene);
  constexpr uint32_t w = 192, h = 108;
  const VkSampleCountFlagBits samples = render::quality_settings(GetParam()).samples;
  std::array<std::unique_ptr<render::OffscreenTarget>, 3> together, apart;
  std::array<render::ViewTarget, 3> views;
  const char* cameras[3] = {"wide", "twoshot", "closeup-a"};
  for (size_t i = 0; i < 3; ++i) {
    together[i] = std::make_unique<render::OffscreenTarget>(*device, render::TargetDesc{w, h, samples});
    apart[i] = std::make_unique<render::OffscreenTarget>(*device, render::TargetDesc{w, h, samples});
    views[i] = {broadcast::preset_view(broadcast::find_preset(models->cameras, cameras[i]), float(w) / float(h)),
                together[i].get()};
  }
  ASSERT_EQ(renderer.render(views), VK_SUCCESS) << renderer.last_error();
  for (size_t i = 0; i < 3; ++i) {
    const render::ViewTarget one{views[i].view, apart[i].get()};
    ASSERT_TRUE(renderer.set_avatars(scene.avatars));
    ASSERT_EQ(renderer.render({&one, 1}), VK_SUCCESS) << renderer.last_error();
  }
  ASSERT_EQ(renderer.finish(), VK_SUCCESS) << renderer.last_error();
  for (size_t i = 0; i < 3; ++i) {
    const render::RgbaImage a = render::read_rgba8(*device, *together[i]);
    const render::RgbaImage b = render::read_rgba8(*device, *apart[i]);
    EXPECT_TRUE(a.rgba == b.rgba) << cameras[i] << ": drawn with the others differs from drawn alone";
  }
  EXPECT_TRUE(device->validation_messages().empty());
}

INSTANTIATE_TEST_SUITE_P(Qualities, ManyViews, ::testing::Values(render::Quality::full, render::Quality::fast),
                         [](const ::testing::TestParamInfo<render::Quality>& q) {
                           return std::string(render::quality_name(q.param));
                         });

}  // namespace
}  // namespace mesen::app
