// The avatars' coarser levels in the show (Renderer::coarse_draws, detail_level.hpp): quality
// fast draws them where they are small on screen, in the views and the shadow map; a larger
// picture of the same shot draws fewer of them; quality full never does.
#include "bundled_show_models.hpp"
#include "lavapipe_device.hpp"
#include "mesen/render/offscreen_target.hpp"
#include "mesen/render/renderer.hpp"
#include "showrender/show_scene.hpp"

#include <gtest/gtest.h>

namespace mesen::app {
namespace {

class CoarseLevel : public ::testing::Test {
 protected:
  void TearDown() override { EXPECT_TRUE(device->validation_messages().empty()); }

  // The coarse draws of one frame of the two-shot at this size.
  uint64_t coarse_draws_of_a_frame(render::Quality quality, uint32_t width_px, uint32_t height_px) {
    render::Renderer renderer(*device, quality);
    const render::Scene scene = upload_show(renderer, *models, seated_poses(*models, {}));
    renderer.set_scene(scene);
    const render::OffscreenTarget target(*device, {width_px, height_px, VK_SAMPLE_COUNT_1_BIT});
    const render::ViewTarget view{
        broadcast::preset_view(broadcast::find_preset(models->cameras, "twoshot"), float(width_px) / float(height_px)),
        &target};
    EXPECT_TRUE(renderer.set_avatars(scene.avatars)) << renderer.last_error();
    EXPECT_EQ(renderer.render({&view, 1}), VK_SUCCESS) << renderer.last_error();
    EXPECT_EQ(renderer.finish(), VK_SUCCESS) << renderer.last_error();
    return renderer.coarse_draws();
  }

  const ShowModels* models = &show::test::bundled_show_models();
  std::unique_ptr<render::Device> device = show::test::lavapipe_device("coarse_level_test");
};

TEST_F(CoarseLevel, FastDrawsThemWhereTheAvatarsAreSmallAndFullNever) {
  // Each avatar has about twenty primitives; at 1280×720 both avatars' coarse levels are drawn in
  // the view and in the shadow map, at 3840×2160 (3 mm is 5 px there) in the shadow map only.
  const uint64_t small = coarse_draws_of_a_frame(render::Quality::fast, 1280, 720);
  const uint64_t large = coarse_draws_of_a_frame(render::Quality::fast, 3840, 2160);
  std::printf("coarse draws in a frame of the two-shot: %llu at 1280x720, %llu at 3840x2160\n",
              static_cast<unsigned long long>(small), static_cast<unsigned long long>(large));
  EXPECT_GE(small, 20u);
  EXPECT_GT(large, 0u) << "the shadow map's texels are larger than 3 mm";
  EXPECT_GE(small, 2 * large - 2) << "the view at 1280x720 draws as many coarse levels as the shadow map";
  EXPECT_EQ(coarse_draws_of_a_frame(render::Quality::full, 1280, 720), 0u);
}

}  // namespace
}  // namespace mesen::app
