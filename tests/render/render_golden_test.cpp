// Fixed scenes from fixed views on lavapipe against golden images (golden_image.hpp).
#include "golden_image.hpp"
#include "mesen/render/png_file.hpp"
#include "test_scenes.hpp"

#include <gtest/gtest.h>

namespace mesen::render::test {
namespace {

using RenderGolden = RenderTest;

constexpr uint32_t width_px = 320;
constexpr uint32_t height_px = 240;
constexpr float aspect = float(width_px) / float(height_px);

TEST_F(RenderGolden, BoxesFromTwoViewsInOneFrame) {
  OffscreenTarget front(*device, {width_px, height_px, VK_SAMPLE_COUNT_1_BIT});
  OffscreenTarget back(*device, {width_px, height_px, VK_SAMPLE_COUNT_1_BIT});
  renderer->set_scene(boxes_on_ground_scene());
  const ViewTarget views[] = {{front_view(aspect), &front}, {back_view(aspect), &back}};
  ASSERT_EQ(renderer->render(views), VK_SUCCESS) << renderer->last_error();
  ASSERT_EQ(renderer->finish(), VK_SUCCESS) << renderer->last_error();
  EXPECT_TRUE(matches_golden("boxes_front", read_rgba8(*device, front)));
  EXPECT_TRUE(matches_golden("boxes_back", read_rgba8(*device, back)));
}

TEST_F(RenderGolden, BoxesFrontWithMsaa) {
  EXPECT_TRUE(
      matches_golden("boxes_front_msaa4", render(boxes_on_ground_scene(), front_view(aspect), width_px, height_px,
                                                 VK_SAMPLE_COUNT_4_BIT)));
}

TEST_F(RenderGolden, ReproducibleFrameAfterFrame) {
  // Determinism (DESIGN.md, Time): the same scene and view give the same bytes every frame,
  // with frames in flight and the previous scene's buffers freed between them.
  OffscreenTarget target(*device, {width_px, height_px, VK_SAMPLE_COUNT_1_BIT});
  const ViewTarget view{front_view(aspect), &target};
  RgbaImage first;
  for (int frame = 0; frame < 4; ++frame) {
    renderer->set_scene(boxes_on_ground_scene());
    ASSERT_EQ(renderer->render({&view, 1}), VK_SUCCESS) << renderer->last_error();
    ASSERT_EQ(renderer->finish(), VK_SUCCESS);
    const RgbaImage image = read_rgba8(*device, target);
    if (frame == 0)
      first = image;
    else
      EXPECT_EQ(image.rgba, first.rgba) << "frame " << frame;
  }
}

TEST(GoldenCompare, CountsPixelsOverTheTolerance) {
  RgbaImage a{10, 10, std::vector<uint8_t>(400, 100)};
  RgbaImage b = a;
  b.rgba[0] = 105;  // at the tolerance: not counted
  b.rgba[4] = 106;  // over it
  b.rgba[9] = 90;
  const ImageDifference d = compare_images(b, a);
  EXPECT_EQ(d.pixels_over_tolerance, 2u);
  EXPECT_EQ(d.max_channel_delta, 10);
  EXPECT_EQ(d.diff.pixel(1, 0)[0], 255);
}

TEST(GoldenCompare, PngRoundTripsExactly) {
  RgbaImage a{3, 2, {}};
  for (int i = 0; i < 24; ++i) a.rgba.push_back(uint8_t(i * 10));
  const std::string path = output_dir() + "/roundtrip.png";
  write_png(path, a);
  const RgbaImage b = read_png(path);
  EXPECT_EQ(b.width_px, 3u);
  EXPECT_EQ(b.rgba, a.rgba);
}

}  // namespace
}  // namespace mesen::render::test
