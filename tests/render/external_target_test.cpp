// Rendering into an image made elsewhere, as an OpenXR runtime makes its swapchain images
// (offscreen_target.hpp, ExternalImage): the picture equals the one in the target's own image,
// byte for byte, mono and stereo, with and without MSAA; the image is left in the layout the
// runtime wants (COLOR_ATTACHMENT_OPTIMAL) and read back from it; a null image is refused.
#include "test_scenes.hpp"

#include <gtest/gtest.h>

#include <array>

namespace mesen::render::test {
namespace {

constexpr uint32_t width_px = 160, height_px = 120;

class ExternalTarget : public RenderTest {
 protected:
  // What an OpenXR runtime hands a Vulkan app: an sRGB colour image with `layers` layers, made
  // for colour attachment, copies out (readback) and in (stereo drawn layer by layer).
  Image runtime_image(uint32_t layers) const {
    return make_image(*device,
                      {width_px, height_px, OffscreenTarget::color_format,
                       VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                       VK_SAMPLE_COUNT_1_BIT, VK_IMAGE_ASPECT_COLOR_BIT, layers},
                      "runtime swapchain image");
  }
  static std::array<View, 2> eyes() {
    std::array<View, 2> v{front_view(float(width_px) / float(height_px)), front_view(float(width_px) / float(height_px))};
    v[0].world_from_view.position_m.x -= 0.032f;
    v[1].world_from_view.position_m.x += 0.032f;
    return v;
  }
  RgbaImage draw(const OffscreenTarget& target, int frames = 1) {
    renderer->set_scene(boxes_on_ground_scene());
    for (int f = 0; f < frames; ++f) {
      if (target.desc().layers == 2) {
        EXPECT_EQ(renderer->render_stereo(eyes()[0], eyes()[1], target), VK_SUCCESS) << renderer->last_error();
      } else {
        const ViewTarget vt{eyes()[0], &target};
        EXPECT_EQ(renderer->render({&vt, 1}), VK_SUCCESS) << renderer->last_error();
      }
    }
    EXPECT_EQ(renderer->finish(), VK_SUCCESS) << renderer->last_error();
    return read_rgba8(*device, target);
  }
};

TEST_F(ExternalTarget, TheRuntimesImageGetsTheSamePictureAsTheTargetsOwn) {
  for (const uint32_t layers : {1u, 2u})
    for (const VkSampleCountFlagBits samples : {VK_SAMPLE_COUNT_1_BIT, VK_SAMPLE_COUNT_4_BIT}) {
      const TargetDesc desc{width_px, height_px, samples, layers};
      const Image image = runtime_image(layers);
      const OffscreenTarget external(*device, desc, ExternalImage{image.get()});
      EXPECT_EQ(external.output_image(), image.get());
      EXPECT_EQ(external.final_layout(), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
      const OffscreenTarget own(*device, desc);
      // Two frames: the second starts from the layout the first left (COLOR_ATTACHMENT_OPTIMAL).
      const RgbaImage in_runtime_image = draw(external, 2), in_own_image = draw(own);
      ASSERT_EQ(in_runtime_image.width_px, width_px * layers);
      EXPECT_EQ(in_runtime_image.rgba, in_own_image.rgba) << layers << " layer(s), " << samples << " sample(s)";
    }
}

TEST_F(ExternalTarget, ANullImageIsRefused) {
  EXPECT_THROW(OffscreenTarget(*device, {width_px, height_px, VK_SAMPLE_COUNT_1_BIT, 2}, ExternalImage{}), std::runtime_error);
}

}  // namespace
}  // namespace mesen::render::test
