// A frame that the GPU never finishes, or a device that is lost, is reported by the call that met
// it and never hangs the render thread (issue 10): the fence wait is replaced by one that fails.
#include "test_scenes.hpp"

#include <gtest/gtest.h>

#include <string>

namespace mesen::render::test {
namespace {

using FrameFaults = RenderTest;

VkResult lost_wait(VkDevice, uint32_t, const VkFence*, VkBool32, uint64_t) { return VK_ERROR_DEVICE_LOST; }
VkResult timed_out_wait(VkDevice, uint32_t, const VkFence*, VkBool32, uint64_t) { return VK_TIMEOUT; }


TEST_F(FrameFaults, ALostDeviceFailsThatFrameAndEveryLaterOneAtOnce) {
  renderer->set_scene(lit_box_scene());
  const OffscreenTarget target(*device, {32, 32, VK_SAMPLE_COUNT_1_BIT});
  const ViewTarget view{front_view(1.0f), &target};
  renderer->set_fence_wait(&lost_wait);
  // Two frames in flight: the third reuses the first's slot and waits for its fence.
  ASSERT_EQ(renderer->render({&view, 1}), VK_SUCCESS) << renderer->last_error();
  ASSERT_EQ(renderer->render({&view, 1}), VK_SUCCESS) << renderer->last_error();
  EXPECT_EQ(renderer->render({&view, 1}), VK_ERROR_DEVICE_LOST);
  EXPECT_NE(renderer->last_error().find("vkWaitForFences (frame): VK_ERROR_DEVICE_LOST"), std::string::npos)
      << renderer->last_error();
  EXPECT_TRUE(renderer->device_lost());
  EXPECT_EQ(renderer->render({&view, 1}), VK_ERROR_DEVICE_LOST);
  EXPECT_EQ(renderer->finish(), VK_ERROR_DEVICE_LOST);
  device->wait_idle();  // the real frames did finish: the test, not the renderer, knows that
}

TEST_F(FrameFaults, AFrameThatTimesOutIsReportedAndWaitedForAgain) {
  renderer->set_scene(lit_box_scene());
  const OffscreenTarget target(*device, {32, 32, VK_SAMPLE_COUNT_1_BIT});
  const ViewTarget view{front_view(1.0f), &target};
  renderer->set_frame_timeout_ms(250);
  renderer->set_fence_wait(&timed_out_wait);
  ASSERT_EQ(renderer->render({&view, 1}), VK_SUCCESS) << renderer->last_error();
  ASSERT_EQ(renderer->render({&view, 1}), VK_SUCCESS) << renderer->last_error();
  EXPECT_EQ(renderer->render({&view, 1}), VK_TIMEOUT);
  EXPECT_NE(renderer->last_error().find("VK_TIMEOUT (the GPU has not finished a frame in 250 ms"), std::string::npos)
      << renderer->last_error();
  EXPECT_FALSE(renderer->device_lost());
  EXPECT_EQ(renderer->finish(), VK_TIMEOUT);
  // The GPU catches up: the same frames are waited for and the renderer goes on (with time to
  // spare for a loaded machine: only the stand-in timed out above).
  renderer->set_fence_wait(&vkWaitForFences);
  renderer->set_frame_timeout_ms(60000);
  EXPECT_EQ(renderer->render({&view, 1}), VK_SUCCESS) << renderer->last_error();
  EXPECT_EQ(renderer->finish(), VK_SUCCESS) << renderer->last_error();
  const RgbaImage image = read_rgba8(*device, target);
  EXPECT_EQ(image.width_px, 32u);
}

}  // namespace
}  // namespace mesen::render::test
