// Stereo targets (two layers, one multiview pass): the eyes differ by the parallax the
// interpupillary distance predicts (worked out here from the pinhole model, not the renderer's
// matrices), multiview gives what two mono renders of the same views give, the pair matches its
// golden side by side (left eye first), and a Vive-sized pair with two avatars renders.
#include "golden_image.hpp"
#include "mesen/avatar/load.hpp"
#include "mesen/render/shapes.hpp"
#include "test_avatar.hpp"
#include "test_scenes.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>

namespace mesen::render::test {
namespace {

using Stereo = RenderTest;

constexpr float ipd_m = 0.064f;

// The eye offset_m along the centre view's +X (its right), looking the same way.
View eye_of(const View& centre, float offset_m, uint32_t layer) {
  View eye = centre;
  eye.world_from_view.position_m += centre.world_from_view.orientation * glm::vec3(offset_m, 0.0f, 0.0f);
  eye.target_layer = layer;
  return eye;
}

// The first column from the left whose colour is not the background's, in row y.
int first_non_background_column(const RgbaImage& image, uint32_t y) {
  const uint8_t* bg = image.pixel(0, y);
  for (uint32_t x = 0; x < image.width_px; ++x) {
    const uint8_t* p = image.pixel(x, y);
    if (p[0] != bg[0] || p[1] != bg[1] || p[2] != bg[2]) return int(x);
  }
  return -1;
}

TEST_F(Stereo, EyesDifferByTheParallaxOfTheirSeparation) {
  // lit_box_scene's 1 m box at the origin, eyes 4 m away on +Z looking down −Z. Its front face
  // (z = 0.5) is 3.5 m deep; its left edge x = −0.5 is to the left of both eyes, so it is the
  // silhouette in both. A pinhole with focal length f_px = (width/2)/tan(half fov) puts a point
  // x_m across and d_m deep at width/2 + f_px·x_m/d_m: the eyes' images of the edge differ by
  // f_px·ipd/d_m (the left eye sees it further right).
  constexpr uint32_t w = 320, h = 160;
  const float half_h_rad = glm::radians(20.0f);
  View centre;
  centre.world_from_view.position_m = {0.0f, 0.0f, 4.0f};
  centre.fov = {-half_h_rad, half_h_rad, std::atan(std::tan(half_h_rad) * h / w),
                -std::atan(std::tan(half_h_rad) * h / w)};
  OffscreenTarget target(*device, {w, h, VK_SAMPLE_COUNT_1_BIT, 2});
  renderer->set_scene(lit_box_scene());
  ASSERT_EQ(renderer->render_stereo(eye_of(centre, -0.5f * ipd_m, 0), eye_of(centre, 0.5f * ipd_m, 1), target),
            VK_SUCCESS)
      << renderer->last_error();
  ASSERT_EQ(renderer->finish(), VK_SUCCESS);
  const RgbaImage left = read_rgba8_layer(*device, target, 0);
  const RgbaImage right = read_rgba8_layer(*device, target, 1);

  const float f_px = 0.5f * float(w) / std::tan(half_h_rad);
  const float depth_m = 3.5f;
  const float predicted_left_px = 0.5f * w + f_px * (-0.5f + 0.5f * ipd_m) / depth_m;
  const float predicted_right_px = 0.5f * w + f_px * (-0.5f - 0.5f * ipd_m) / depth_m;
  // A pixel is covered when its centre (x + 0.5) is inside the edge (top-left rule aside).
  const int expected_left = int(std::ceil(predicted_left_px - 0.5f));
  const int expected_right = int(std::ceil(predicted_right_px - 0.5f));
  for (const uint32_t y : {h / 2, h / 2 + 10}) {
    const int edge_left = first_non_background_column(left, y);
    const int edge_right = first_non_background_column(right, y);
    EXPECT_NEAR(edge_left, expected_left, 1) << "row " << y;
    EXPECT_NEAR(edge_right, expected_right, 1) << "row " << y;
    EXPECT_NEAR(edge_left - edge_right, f_px * ipd_m / depth_m, 1.0) << "row " << y;  // about 8 px
  }
}

// boxes_on_ground_scene with the test avatar (MToon with outline, PBR face): every pipeline.
class StereoWithAvatar : public RenderTest {
 protected:
  void SetUp() override {
    RenderTest::SetUp();
    scene = boxes_on_ground_scene();
    avatar::AvatarPose pose;
    pose.world_from_model = glm::translate(glm::mat4(1.0f), {0.0f, -0.8f, 0.6f});
    pose.expression_weights["aa"] = 0.5f;
    scene.avatars.push_back({renderer->add_avatar(load_test_avatar()), pose});
  }
  // HMD-like eyes: each FOV asymmetric, wider on the outside (as OpenXR reports them).
  static std::array<View, 2> eyes(float aspect) {
    const View centre = front_view(aspect);
    View left = eye_of(centre, -0.5f * ipd_m, 0);
    View right = eye_of(centre, 0.5f * ipd_m, 1);
    left.fov = {-0.45f, 0.38f, 0.40f, -0.42f};
    right.fov = {-0.38f, 0.45f, 0.40f, -0.42f};
    return {left, right};
  }
  Scene scene;
};

// The stereo target's layers against two mono targets of the same views, drawn in one frame
// (stereo and mono passes interleaved); the largest channel difference per layer and how many
// pixels differ by more than 1/255.
std::array<ImageDifference, 2> stereo_against_mono(Device& device, Renderer& renderer, const Scene& scene,
                                                   const std::array<View, 2>& views, uint32_t w, uint32_t h) {
  OffscreenTarget stereo(device, {w, h, VK_SAMPLE_COUNT_4_BIT, 2});
  OffscreenTarget mono_left(device, {w, h, VK_SAMPLE_COUNT_4_BIT});
  OffscreenTarget mono_right(device, {w, h, VK_SAMPLE_COUNT_4_BIT});
  renderer.set_scene(scene);
  View left_mono = views[0], right_mono = views[1];
  left_mono.target_layer = right_mono.target_layer = 0;
  const ViewTarget all[] = {{left_mono, &mono_left}, {views[1], &stereo}, {right_mono, &mono_right}, {views[0], &stereo}};
  EXPECT_EQ(renderer.render(all), VK_SUCCESS) << renderer.last_error();
  EXPECT_EQ(renderer.finish(), VK_SUCCESS);
  const RgbaImage mono[2] = {read_rgba8(device, mono_left), read_rgba8(device, mono_right)};
  EXPECT_NE(mono[0].rgba, mono[1].rgba);  // the eyes do differ
  std::array<ImageDifference, 2> d;
  for (uint32_t layer = 0; layer < 2; ++layer) {
    const RgbaImage layered = read_rgba8_layer(device, stereo, layer);
    d[layer] = compare_images(layered, mono[layer]);
    d[layer].pixels_over_tolerance = 0;  // recount at 1/255
    for (size_t i = 0; i < layered.rgba.size(); i += 4)
      for (size_t c = 0; c < 3; ++c)
        if (std::abs(int(layered.rgba[i + c]) - int(mono[layer].rgba[i + c])) > 1) {
          ++d[layer].pixels_over_tolerance;
          break;
        }
  }
  return d;
}

TEST_F(StereoWithAvatar, StereoEqualsTwoMonoRenders) {
  // In the mode this device draws stereo with (layer by layer on lavapipe, else multiview).
  for (const ImageDifference& d : stereo_against_mono(*device, *renderer, scene, eyes(160.0f / 150.0f), 160, 150))
    EXPECT_LE(d.max_channel_delta, 1);
}

TEST_F(StereoWithAvatar, MultiviewEqualsTwoMonoRendersInsideTheFrustum) {
  // Multiview itself, forced, on every device. On lavapipe it is only right for triangles that
  // need no clipping (renderer.hpp, StereoMode), so the ground here is small enough for both eyes
  // to see all of it: the meshes then come out the same pixel for pixel. With the avatar a few
  // pixels of its thin arm still differ on lavapipe (up to 77/255 on at most 10 pixels of 24000),
  // so there the check is the golden images' tolerance.
  renderer->set_stereo_mode(StereoMode::multiview);
  scene.meshes[0] = make_ground_plane(3.0f);
  Scene meshes_only = scene;
  meshes_only.avatars.clear();
  const std::array<View, 2> views = eyes(160.0f / 150.0f);
  for (const ImageDifference& d : stereo_against_mono(*device, *renderer, meshes_only, views, 160, 150))
    EXPECT_LE(d.max_channel_delta, 1);
  for (const ImageDifference& d : stereo_against_mono(*device, *renderer, scene, views, 160, 150))
    EXPECT_LE(double(d.pixels_over_tolerance), golden_max_fraction_over * double(d.pixel_count));
}

TEST_F(StereoWithAvatar, PairMatchesItsGoldenSideBySide) {
  constexpr uint32_t w = 160, h = 150;
  const std::array<View, 2> views = eyes(float(w) / float(h));
  OffscreenTarget stereo(*device, {w, h, VK_SAMPLE_COUNT_4_BIT, 2});
  renderer->set_scene(scene);
  ASSERT_EQ(renderer->render_stereo(views[0], views[1], stereo), VK_SUCCESS) << renderer->last_error();
  ASSERT_EQ(renderer->finish(), VK_SUCCESS);
  const RgbaImage pair = read_rgba8(*device, stereo);
  ASSERT_EQ(pair.width_px, 2 * w);
  const RgbaImage left = read_rgba8_layer(*device, stereo, 0);
  EXPECT_EQ(0, std::memcmp(pair.pixel(0, h / 2), left.pixel(0, h / 2), w * 4));  // left eye first
  EXPECT_TRUE(matches_golden("stereo_pair_msaa4", pair));
}

TEST_F(Stereo, ViewsThatDoNotFitTheirTargetsFailTheFrame) {
  OffscreenTarget stereo(*device, {32, 32, VK_SAMPLE_COUNT_1_BIT, 2});
  renderer->set_scene(lit_box_scene());
  View v = front_view(1.0f);
  const ViewTarget one_eye{v, &stereo};
  EXPECT_EQ(renderer->render({&one_eye, 1}), VK_ERROR_UNKNOWN);
  EXPECT_NE(renderer->last_error().find("layer 0 only"), std::string::npos) << renderer->last_error();
  v.target_layer = 2;
  const ViewTarget past{v, &stereo};
  EXPECT_EQ(renderer->render({&past, 1}), VK_ERROR_UNKNOWN);
  EXPECT_NE(renderer->last_error().find("names layer 2 of a target with 2"), std::string::npos)
      << renderer->last_error();
  EXPECT_THROW(OffscreenTarget(*device, {32, 32, VK_SAMPLE_COUNT_1_BIT, 3}), std::runtime_error);
}

TEST_F(Stereo, ViveSizedPairWithTwoAvatars) {
  // The Vive's recommended 1512×1680 per eye with both bundled avatars (one sample: MSAA per
  // layer is checked at small sizes above, and 4× here would double the test's time on lavapipe).
  const std::string dir = std::string(MESEN_ASSETS_DIR) + "/avatars/";
  if (!std::filesystem::exists(dir + "host.vrm") || !std::filesystem::exists(dir + "guest.vrm"))
    GTEST_SKIP() << "bundled avatars are not there";
  Scene scene = boxes_on_ground_scene();
  for (const char* name : {"host.vrm", "guest.vrm"}) {
    avatar::AvatarPose pose;
    pose.world_from_model = glm::translate(glm::mat4(1.0f), {scene.avatars.empty() ? -0.5f : 0.5f, 0.0f, 1.5f});
    scene.avatars.push_back({renderer->add_avatar(avatar::load_avatar(dir + name)), pose});
  }
  constexpr uint32_t w = 1512, h = 1680;
  OffscreenTarget stereo(*device, {w, h, VK_SAMPLE_COUNT_1_BIT, 2});
  renderer->set_scene(scene);
  View centre;
  centre.world_from_view = look_at({0.0f, 1.3f, 3.5f}, {0.0f, 1.0f, 1.5f});
  ASSERT_EQ(renderer->render_stereo(eye_of(centre, -0.5f * ipd_m, 0), eye_of(centre, 0.5f * ipd_m, 1), stereo),
            VK_SUCCESS)
      << renderer->last_error();
  ASSERT_EQ(renderer->finish(), VK_SUCCESS);
  const RgbaImage pair = read_rgba8(*device, stereo);
  EXPECT_EQ(pair.width_px, 2 * w);
  // The avatars stand in the middle of each eye's picture: not the clear colour there.
  const uint8_t* bg = pair.pixel(2, 2);
  for (const uint32_t x : {w / 2, w + w / 2}) {
    const uint8_t* p = pair.pixel(x, h / 2);
    EXPECT_FALSE(p[0] == bg[0] && p[1] == bg[1] && p[2] == bg[2]) << "column " << x;
  }
}

}  // namespace
}  // namespace mesen::render::test
