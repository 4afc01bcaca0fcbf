// Fixed scenes and views for the render tests, and the device they run on: lavapipe with the
// Khronos validation layer, whose messages every test requires to be none.
#pragma once

#include "mesen/render/device.hpp"
#include "mesen/render/offscreen_target.hpp"
#include "mesen/render/renderer.hpp"
#include "mesen/render/scene.hpp"
#include "mesen/render/view.hpp"

#include <glm/vec2.hpp>

#include <gtest/gtest.h>

#include <memory>

namespace mesen::render::test {

// One white 1 m box at the origin on nothing, lit from +X, +Y, +Z (light travels along
// −(2, 4, 1)), ambient 0.1, clear colour linear (0.2, 0.3, 0.4).
Scene lit_box_scene();
inline const glm::vec3 lit_box_light_travel = glm::vec3(-2.0f, -4.0f, -1.0f);
inline const glm::vec4 lit_box_clear = glm::vec4(0.2f, 0.3f, 0.4f, 1.0f);
inline constexpr float lit_box_ambient = 0.1f;

// Three coloured boxes on a grey ground plane, one turned, lit from above and to the side.
Scene boxes_on_ground_scene();
// Two views of boxes_on_ground_scene: a wide one from the front right and a high one from the
// back left with an asymmetric (HMD-like) field of view.
View front_view(float aspect);
View back_view(float aspect);

// The device and renderer under validation; TearDown fails the test on any validation message.
class RenderTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;
  // Renders the scene from one view into a fresh target of this size and reads it back.
  RgbaImage render(const Scene& scene, const View& view, uint32_t width_px, uint32_t height_px,
                   VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT);

  std::unique_ptr<Device> device;
  std::unique_ptr<Renderer> renderer;
};

// The pixel (column, row) where a world point lands in a width × height image of this view, from
// the view's matrices (tested against trigonometry in view_test.cpp).
glm::ivec2 pixel_of(const View& view, const glm::vec3& p_world, uint32_t width_px, uint32_t height_px);

// The sRGB encoding of a linear value in 0..1 as an 8-bit code (IEC 61966-2-1, the formula the
// Vulkan spec's "sRGB transfer functions" section gives).
int srgb_code(float linear);

}  // namespace mesen::render::test
