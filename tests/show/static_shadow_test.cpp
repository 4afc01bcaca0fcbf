// The set's shadow kept between frames (Renderer::set_static_shadow_cache): a frame drawn over
// the kept map equals one whose casters are all drawn afresh, byte for byte, and the kept map is
// drawn again only when a fixed caster moves.
#include "bundled_show_models.hpp"
#include "lavapipe_device.hpp"
#include "mesen/render/offscreen_target.hpp"
#include "mesen/render/renderer.hpp"
#include "showrender/show_scene.hpp"

#include <gtest/gtest.h>

namespace mesen::app {
namespace {

class StaticShadow : public ::testing::Test {
 protected:
  void TearDown() override { EXPECT_TRUE(device->validation_messages().empty()); }

  // Three frames of the two-shot, the avatars' poses handed over each time as in a show.
  render::RgbaImage frames(render::Renderer& renderer, const render::Scene& scene, int count) {
    const render::OffscreenTarget target(*device, {192, 108, VK_SAMPLE_COUNT_1_BIT});
    const render::ViewTarget view{
        broadcast::preset_view(broadcast::find_preset(models->cameras, "twoshot"), 192.0f / 108.0f), &target};
    for (int k = 0; k < count; ++k) {
      EXPECT_TRUE(renderer.set_avatars(scene.avatars)) << renderer.last_error();
      EXPECT_EQ(renderer.render({&view, 1}), VK_SUCCESS) << renderer.last_error();
    }
    EXPECT_EQ(renderer.finish(), VK_SUCCESS) << renderer.last_error();
    return render::read_rgba8(*device, target);
  }

  const ShowModels* models = &show::test::bundled_show_models();
  std::unique_ptr<render::Device> device = show::test::lavapipe_device("static_shadow_test");
};

TEST_F(StaticShadow, TheKeptMapGivesTheSamePictureAsCastingEverythingAfresh) {
  render::Renderer kept(*device, render::Quality::fast);
  const render::Scene scene = upload_show(kept, *models, seated_poses(*models, {}));
  ASSERT_TRUE(scene.avatars[0].fixed);
  kept.set_scene(scene);
  const render::RgbaImage with_cache = frames(kept, scene, 3);
  EXPECT_EQ(kept.static_shadow_draws(), 1u) << "the set did not move: its map is drawn once";

  render::Renderer afresh(*device, render::Quality::fast);
  afresh.set_static_shadow_cache(false);
  afresh.set_scene(upload_show(afresh, *models, seated_poses(*models, {})));
  const render::RgbaImage without = frames(afresh, scene, 1);
  EXPECT_EQ(afresh.static_shadow_draws(), 0u);
  ASSERT_EQ(with_cache.rgba.size(), without.rgba.size());
  EXPECT_TRUE(with_cache.rgba == without.rgba) << "the kept shadow differs from a freshly drawn one";
}

TEST_F(StaticShadow, MovingTheSetDrawsItsMapAgain) {
  render::Renderer renderer(*device, render::Quality::fast);
  render::Scene scene = upload_show(renderer, *models, seated_poses(*models, {}));
  renderer.set_scene(scene);
  frames(renderer, scene, 2);
  EXPECT_EQ(renderer.static_shadow_draws(), 1u);
  scene.avatars[0].pose.world_from_model[3] += glm::vec4(0.1f, 0.0f, 0.0f, 0.0f);  // the set 10 cm to the side
  frames(renderer, scene, 2);
  EXPECT_EQ(renderer.static_shadow_draws(), 2u);
}

}  // namespace
}  // namespace mesen::app
