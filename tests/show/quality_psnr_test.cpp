// Quality fast stays close to full (issue 10): the bundled set with both avatars from the wide,
// two-shot and close-up cameras at 1280×720, PSNR of fast against full over the RGB channels
// (10·log10(255² / mean squared error)) at least 30 dB. The figures are printed.
#include "lavapipe_device.hpp"
#include "mesen/render/offscreen_target.hpp"
#include "mesen/render/quality.hpp"
#include "mesen/render/renderer.hpp"
#include "showrender/show_scene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace mesen::app {
namespace {

double psnr_db(const render::RgbaImage& a, const render::RgbaImage& b) {
  double squared = 0.0;
  size_t n = 0;
  for (size_t i = 0; i < a.rgba.size(); ++i) {
    if (i % 4 == 3) continue;  // alpha
    const double d = double(a.rgba[i]) - double(b.rgba[i]);
    squared += d * d;
    ++n;
  }
  const double mse = squared / double(n);
  return mse == 0.0 ? INFINITY : 10.0 * std::log10(255.0 * 255.0 / mse);
}

render::RgbaImage picture(render::Device& device, const ShowModels& models, render::Quality quality, const char* camera) {
  constexpr uint32_t w = 1280, h = 720;
  render::Renderer renderer(device, quality);
  renderer.set_scene(upload_show(renderer, models, seated_poses(models, {})));
  const render::OffscreenTarget target(device, {w, h, render::quality_settings(quality).samples});
  const render::ViewTarget view{broadcast::preset_view(broadcast::find_preset(models.cameras, camera), float(w) / float(h)),
                                &target};
  EXPECT_EQ(renderer.render({&view, 1}), VK_SUCCESS) << renderer.last_error();
  EXPECT_EQ(renderer.finish(), VK_SUCCESS) << renderer.last_error();
  return render::read_rgba8(device, target);
}

TEST(QualityPsnr, FastIsWithin30DbOfFullFromEveryCamera) {
  const ShowModels models = load_show_models(bundled_set_path(), bundled_avatar_paths());
  const auto device = show::test::lavapipe_device("quality_psnr_test");
  for (const char* camera : {"wide", "twoshot", "closeup-a", "closeup-b"}) {
    const render::RgbaImage full = picture(*device, models, render::Quality::full, camera);
    const render::RgbaImage fast = picture(*device, models, render::Quality::fast, camera);
    ASSERT_EQ(full.rgba.size(), fast.rgba.size());
    const double db = psnr_db(full, fast);
    std::printf("PSNR fast vs full, camera %-9s 1280x720: %.1f dB\n", camera, db);
    EXPECT_GE(db, 30.0) << camera;
    EXPECT_LT(db, 99.0) << camera << ": the two levels drew the same picture; fast is not fast";
  }
  EXPECT_TRUE(device->validation_messages().empty());
}

}  // namespace
}  // namespace mesen::app
