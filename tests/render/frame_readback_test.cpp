// The readback ring (frame_readback.hpp): frames come back in order, each with its own picture,
// without the render thread waiting; a full ring drops and counts instead of blocking.
#include "mesen/render/frame_readback.hpp"
#include "test_scenes.hpp"

#include <gtest/gtest.h>

namespace mesen::render::test {
namespace {

using FrameReadbackTest = RenderTest;

// Frame k of the test clears to a red of 40·k (linear 0…1 through the sRGB target): each
// picture says which frame it is.
Scene scene_for_frame(int k) {
  Scene s = lit_box_scene();
  s.clear_color = glm::vec4(float(k) * 0.1f, 0.0f, 0.0f, 1.0f);
  return s;
}

TEST_F(FrameReadbackTest, FinishedFramesComeBackInOrderWithTheirOwnPictures) {
  const OffscreenTarget target(*device, {16, 8, VK_SAMPLE_COUNT_1_BIT});
  FrameReadback ring(*device, target, 3);
  EXPECT_FALSE(ring.take(renderer->completed_frame()).has_value()) << "nothing drawn yet";
  View view = front_view(2.0f);
  view.world_from_view.position_m += glm::vec3(0.0f, 50.0f, 0.0f);  // above the box, looking past it: clear colour
  const ViewTarget vt{view, &target};
  FrameReadback* const readbacks[1] = {&ring};
  for (int k = 1; k <= 5; ++k) {
    renderer->set_scene(scene_for_frame(k));
    ASSERT_EQ(renderer->render({&vt, 1}, readbacks), VK_SUCCESS) << renderer->last_error();
  }
  ASSERT_EQ(renderer->finish(), VK_SUCCESS);
  EXPECT_EQ(renderer->completed_frame(), renderer->submitted_frame());
  // Three slots, none taken while five frames were drawn: frames 1-3 kept, 4 and 5 dropped.
  EXPECT_EQ(ring.dropped(), 2u);
  for (uint64_t expected = 1; expected <= 3; ++expected) {
    const auto picture = ring.take(renderer->completed_frame());
    ASSERT_TRUE(picture.has_value()) << "frame " << expected;
    EXPECT_EQ(picture->frame, expected);
    ASSERT_EQ(picture->rgba.size(), 16u * 8u * 4u);
    EXPECT_EQ(int(picture->rgba[0]), srgb_code(0.1f * float(expected))) << "frame " << expected;
    EXPECT_FALSE(ring.take(renderer->completed_frame()).has_value()) << "one picture out at a time";
    ring.release();
  }
  EXPECT_FALSE(ring.take(renderer->completed_frame()).has_value());
  // Freed slots take new frames, and the picture equals a plain readback's.
  ASSERT_EQ(renderer->render({&vt, 1}, readbacks), VK_SUCCESS);
  ASSERT_EQ(renderer->finish(), VK_SUCCESS);
  const auto picture = ring.take(renderer->completed_frame());
  ASSERT_TRUE(picture.has_value());
  EXPECT_EQ(picture->frame, renderer->submitted_frame());
  const RgbaImage plain = read_rgba8(*device, target);
  EXPECT_TRUE(std::equal(plain.rgba.begin(), plain.rgba.end(), picture->rgba.begin()));
  ring.release();
}

TEST_F(FrameReadbackTest, AFrameThatFailsGivesItsSlotBack) {
  const OffscreenTarget target(*device, {8, 8, VK_SAMPLE_COUNT_1_BIT});
  const OffscreenTarget stereo(*device, {8, 8, VK_SAMPLE_COUNT_1_BIT, 2});
  FrameReadback ring(*device, target, 1);
  renderer->set_scene(lit_box_scene());
  FrameReadback* const readbacks[1] = {&ring};
  const ViewTarget one_eye{front_view(1.0f), &stereo};  // a stereo target with one view fails the frame
  EXPECT_NE(renderer->render({&one_eye, 1}, readbacks), VK_SUCCESS);
  const ViewTarget vt{front_view(1.0f), &target};
  ASSERT_EQ(renderer->render({&vt, 1}, readbacks), VK_SUCCESS) << renderer->last_error();
  ASSERT_EQ(renderer->finish(), VK_SUCCESS);
  EXPECT_EQ(ring.dropped(), 0u);
  const auto picture = ring.take(renderer->completed_frame());
  ASSERT_TRUE(picture.has_value());
  EXPECT_EQ(picture->frame, renderer->submitted_frame());
  ring.release();
}

}  // namespace
}  // namespace mesen::render::test
