// What the pictures must show, from the scene's own numbers (not from the goldens): the clear
// colour, Lambert shading of each face, depth order, MSAA edges.
#include "mesen/render/shapes.hpp"
#include "test_scenes.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>

namespace mesen::render::test {
namespace {

using RenderPixels = RenderTest;

constexpr uint32_t width_px = 160;
constexpr uint32_t height_px = 120;

// The pixel where a world point lands, from the view's matrices (tested against trigonometry in
// view_test.cpp).
glm::ivec2 pixel_of(const View& view, const glm::vec3& p_world) {
  const glm::vec4 clip = clip_from_view(view.fov, view.near_m, view.far_m) * view_from_world(view.world_from_view) *
                         glm::vec4(p_world, 1.0f);
  const glm::vec2 ndc = glm::vec2(clip) / clip.w;
  return glm::ivec2((ndc.x * 0.5f + 0.5f) * float(width_px), (ndc.y * 0.5f + 0.5f) * float(height_px));
}

// The 8-bit code a white face with this outward normal gets under lit_box_scene's light.
int expected_face_code(const glm::vec3& normal) {
  const float lambert = std::max(0.0f, glm::dot(normal, -glm::normalize(lit_box_light_travel)));
  return srgb_code(lit_box_ambient + 0.8f * lambert);
}

View box_view(const glm::vec3& eye_m) {
  View v;
  v.world_from_view = look_at(eye_m, glm::vec3(0.0f));
  v.fov = symmetric_fov(glm::radians(40.0f), float(width_px) / float(height_px));
  return v;
}

TEST_F(RenderPixels, BackgroundIsTheClearColourSrgbEncoded) {
  const RgbaImage image = render(lit_box_scene(), box_view({3.0f, 2.0f, 4.0f}), width_px, height_px);
  const uint8_t* corner = image.pixel(2, 2);
  EXPECT_NEAR(corner[0], srgb_code(lit_box_clear.r), 1);
  EXPECT_NEAR(corner[1], srgb_code(lit_box_clear.g), 1);
  EXPECT_NEAR(corner[2], srgb_code(lit_box_clear.b), 1);
  EXPECT_EQ(corner[3], 255);
}

TEST_F(RenderPixels, EachFaceHasItsLambertShade) {
  // From +X+Y+Z the camera sees the +X, +Y and +Z faces; from −X−Z the −X and −Z ones, which the
  // light does not reach (ambient only).
  const View front = box_view({3.0f, 2.0f, 4.0f});
  const RgbaImage image = render(lit_box_scene(), front, width_px, height_px);
  const struct {
    glm::vec3 normal;
  } faces[] = {{{1, 0, 0}}, {{0, 1, 0}}, {{0, 0, 1}}};
  int codes[3];
  for (int i = 0; i < 3; ++i) {
    const glm::ivec2 p = pixel_of(front, 0.5f * faces[i].normal);  // the face's centre
    codes[i] = image.pixel(uint32_t(p.x), uint32_t(p.y))[0];
    EXPECT_NEAR(codes[i], expected_face_code(faces[i].normal), 2) << "face " << i;
    EXPECT_EQ(image.pixel(uint32_t(p.x), uint32_t(p.y))[0], image.pixel(uint32_t(p.x), uint32_t(p.y))[2]);  // white
  }
  EXPECT_GT(codes[1], codes[0]);  // top (cos 0.87) brighter than +X (0.44) brighter than +Z (0.22)
  EXPECT_GT(codes[0], codes[2]);

  const View back = box_view({-3.0f, 2.0f, -4.0f});
  const RgbaImage behind = render(lit_box_scene(), back, width_px, height_px);
  for (const glm::vec3 n : {glm::vec3(-1, 0, 0), glm::vec3(0, 0, -1)}) {
    const glm::ivec2 p = pixel_of(back, 0.5f * n);
    EXPECT_NEAR(behind.pixel(uint32_t(p.x), uint32_t(p.y))[0], srgb_code(lit_box_ambient), 2);
  }
}

TEST_F(RenderPixels, TheNearerBoxHidesTheFartherWhateverTheDrawOrder) {
  Scene scene = lit_box_scene();
  scene.materials = {{glm::vec4(1.0f, 0.0f, 0.0f, 1.0f)}, {glm::vec4(0.0f, 0.0f, 1.0f, 1.0f)}};
  // Blue far (drawn last), red near: the camera on +Z looks down −Z through both.
  scene.instances = {{0, 0, glm::translate(glm::mat4(1.0f), {0.0f, 0.0f, 1.0f})},
                     {0, 1, glm::translate(glm::mat4(1.0f), {0.0f, 0.0f, -2.0f})}};
  const View view = box_view({0.0f, 0.0f, 6.0f});
  const RgbaImage image = render(scene, view, width_px, height_px);
  const uint8_t* centre = image.pixel(width_px / 2, height_px / 2);
  EXPECT_GT(centre[0], 20);
  EXPECT_EQ(centre[2], 0);
}

TEST_F(RenderPixels, MsaaBlendsEdgesAndLeavesFacesAlone) {
  const View view = box_view({3.0f, 2.0f, 4.0f});
  const RgbaImage one = render(lit_box_scene(), view, width_px, height_px, VK_SAMPLE_COUNT_1_BIT);
  const RgbaImage four = render(lit_box_scene(), view, width_px, height_px, VK_SAMPLE_COUNT_4_BIT);
  // Inside a face every sample sees the same colour; along the silhouette some pixels take a mix
  // of the face and the background that one sample per pixel cannot give.
  const glm::ivec2 top = pixel_of(view, {0.0f, 0.5f, 0.0f});
  EXPECT_NEAR(four.pixel(uint32_t(top.x), uint32_t(top.y))[0], one.pixel(uint32_t(top.x), uint32_t(top.y))[0], 1);
  auto is_mix = [](const uint8_t* p) {  // neither the white-ish faces (r = g = b) nor background
    return p[0] != p[2] && !(p[0] == srgb_code(lit_box_clear.r) && p[2] == srgb_code(lit_box_clear.b));
  };
  int mixed_one = 0;
  int mixed_four = 0;
  for (uint32_t y = 0; y < height_px; ++y)
    for (uint32_t x = 0; x < width_px; ++x) {
      mixed_one += is_mix(one.pixel(x, y));
      mixed_four += is_mix(four.pixel(x, y));
    }
  EXPECT_EQ(mixed_one, 0);
  EXPECT_GT(mixed_four, 100);
}

TEST_F(RenderPixels, BadScenesAreRejectedNamingTheProblem) {
  Scene scene = lit_box_scene();
  scene.instances[0].mesh = 3;
  try {
    renderer->set_scene(scene);
    FAIL() << "set_scene accepted an instance of a missing mesh";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "scene instance 0 names mesh 3 of 1");
  }
  scene = lit_box_scene();
  scene.meshes[0].indices.back() = 24;
  EXPECT_THROW(renderer->set_scene(scene), std::invalid_argument);
}

}  // namespace
}  // namespace mesen::render::test
