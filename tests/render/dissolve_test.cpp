// The dissolve (dissolve.hpp): one picture laid over another in the same frame, weighed in linear
// light, before the readback; the outgoing picture itself untouched; targets that cannot be
// blended fail the frame with a message, and the next frame is fine.
#include "mesen/render/dissolve.hpp"
#include "test_scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mesen::render::test {
namespace {

class DissolveTest : public RenderTest {
 protected:
  void expect_dissolves(VkSampleCountFlagBits samples);
};

float linear_of(uint8_t code) {
  const float c = float(code) / 255.0f;
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

// The largest difference in codes between `got` and w·a + (1 − w)·b mixed in linear light.
int worst_code_error(const RgbaImage& got, const RgbaImage& a, const RgbaImage& b, float w) {
  int worst = 0;
  for (size_t i = 0; i < got.rgba.size(); ++i) {
    if (i % 4 == 3) continue;  // alpha
    const int want = srgb_code(w * linear_of(a.rgba[i]) + (1.0f - w) * linear_of(b.rgba[i]));
    worst = std::max(worst, std::abs(int(got.rgba[i]) - want));
  }
  return worst;
}

void DissolveTest::expect_dissolves(VkSampleCountFlagBits samples) {
  constexpr uint32_t kW = 64, kH = 36;
  const float aspect = float(kW) / float(kH);
  renderer->set_scene(boxes_on_ground_scene());
  const RgbaImage outgoing = render(boxes_on_ground_scene(), front_view(aspect), kW, kH, samples);
  const RgbaImage incoming = render(boxes_on_ground_scene(), back_view(aspect), kW, kH, samples);
  ASSERT_NE(outgoing.rgba, incoming.rgba) << "two different shots";
  const OffscreenTarget from(*device, {kW, kH, samples}), onto(*device, {kW, kH, samples});
  const ViewTarget views[2] = {{front_view(aspect), &from}, {back_view(aspect), &onto}};
  for (const float w : {0.0f, 0.25f, 0.5f, 1.0f}) {
    const Dissolve dissolve{&from, &onto, w};
    ASSERT_EQ(renderer->render(views, {}, {&dissolve, 1}), VK_SUCCESS) << renderer->last_error();
    ASSERT_EQ(renderer->finish(), VK_SUCCESS);
    const RgbaImage mixed = read_rgba8(*device, onto);
    EXPECT_LE(worst_code_error(mixed, outgoing, incoming, w), 1) << "weight " << w;
    EXPECT_EQ(read_rgba8(*device, from).rgba, outgoing.rgba) << "the outgoing picture is left as it was";
  }
}

TEST_F(DissolveTest, TheOutgoingPictureIsLaidOverTheIncomingByItsWeight) { expect_dissolves(VK_SAMPLE_COUNT_1_BIT); }

TEST_F(DissolveTest, MultisampledPicturesDissolveAfterTheirResolve) { expect_dissolves(VK_SAMPLE_COUNT_4_BIT); }

TEST_F(DissolveTest, PicturesThatCannotBeBlendedFailTheFrameAndTheNextIsFine) {
  renderer->set_scene(boxes_on_ground_scene());
  const OffscreenTarget a(*device, {32, 18}), b(*device, {32, 18}), small(*device, {16, 9});
  const OffscreenTarget stereo(*device, {32, 18, VK_SAMPLE_COUNT_1_BIT, 2});
  const ViewTarget views[3] = {{front_view(16.0f / 9.0f), &a}, {back_view(16.0f / 9.0f), &b}, {front_view(16.0f / 9.0f), &small}};
  const Dissolve sizes{&a, &small, 0.5f};
  EXPECT_EQ(renderer->render(views, {}, {&sizes, 1}), VK_ERROR_UNKNOWN);
  EXPECT_NE(renderer->last_error().find("32x18 onto 16x9"), std::string::npos) << renderer->last_error();
  const Dissolve itself{&a, &a, 0.5f};
  EXPECT_EQ(renderer->render(views, {}, {&itself, 1}), VK_ERROR_UNKNOWN);
  const Dissolve layers{&stereo, &b, 0.5f};
  EXPECT_EQ(renderer->render(views, {}, {&layers, 1}), VK_ERROR_UNKNOWN);
  EXPECT_NE(renderer->last_error().find("one-layer"), std::string::npos) << renderer->last_error();
  const Dissolve fine{&a, &b, 0.5f};
  EXPECT_EQ(renderer->render(views, {}, {&fine, 1}), VK_SUCCESS) << renderer->last_error();
  EXPECT_EQ(renderer->finish(), VK_SUCCESS);
}

}  // namespace
}  // namespace mesen::render::test
