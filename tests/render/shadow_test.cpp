// The one shadowing light against geometry worked out on the CPU (not from the renderer): a box
// on a ground plane lit from a known direction throws a footprint whose ground pixels get the
// ambient only, so they are darker than the lit ground by ambient / (ambient + colour·cosθ);
// ground outside the footprint stays lit; a skinned (GPU-posed) arm casts too, unless its
// masked texels are cut out.
#include "mesen/render/shapes.hpp"
#include "test_avatar.hpp"
#include "test_scenes.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace mesen::render::test {
namespace {

using ShadowPixels = RenderTest;

constexpr uint32_t width_px = 240;
constexpr uint32_t height_px = 180;
constexpr float ground_albedo = 0.5f;
constexpr float ambient = 0.2f;
constexpr float light_level = 0.8f;

// A 1 m box standing on the origin (y 0..1) on an 8 m grey ground; the light travels along
// (−1, −1, 0): 45° down towards −X.
Scene box_on_ground(bool casts_shadows) {
  Scene scene;
  scene.meshes = {make_ground_plane(8.0f), make_box(glm::vec3(1.0f))};
  scene.materials = {{glm::vec4(glm::vec3(ground_albedo), 1.0f)}, {glm::vec4(0.8f, 0.3f, 0.2f, 1.0f)}};
  scene.instances = {{0, 0, glm::mat4(1.0f)}, {1, 1, glm::translate(glm::mat4(1.0f), {0.0f, 0.5f, 0.0f})}};
  scene.light.direction_world = glm::normalize(glm::vec3(-1.0f, -1.0f, 0.0f));
  scene.light.color = glm::vec3(light_level);
  scene.light.ambient = glm::vec3(ambient);
  scene.light.casts_shadows = casts_shadows;
  scene.clear_color = glm::vec4(0.05f, 0.05f, 0.08f, 1.0f);
  return scene;
}

// Where a point p goes down the light onto the ground (y = 0): p + t·travel with p.y + t·travel.y = 0.
glm::vec3 onto_ground(const glm::vec3& p, const glm::vec3& travel) { return p - travel * (p.y / travel.y); }

View camera(float aspect) {
  View v;
  v.world_from_view = look_at({0.0f, 3.0f, 5.0f}, {-0.3f, 0.0f, 0.0f});
  v.fov = symmetric_fov(glm::radians(50.0f), aspect);
  return v;
}

int red_at(const RgbaImage& image, const View& view, const glm::vec3& p_world) {
  const glm::ivec2 px = pixel_of(view, p_world, width_px, height_px);
  return image.pixel(uint32_t(px.x), uint32_t(px.y))[0];
}

TEST_F(ShadowPixels, BoxShadowOnTheGroundHasTheAmbientOverLitRatio) {
  const Scene scene = box_on_ground(true);
  const glm::vec3 travel = scene.light.direction_world;
  // The footprint: the box's base (x, z in ±0.5) swept to its top's image on the ground, the top
  // (y = 1) landing 1 m towards −X: x in −1.5..0.5, z in ±0.5.
  const glm::vec3 top_corner = onto_ground({-0.5f, 1.0f, 0.5f}, travel);
  ASSERT_NEAR(top_corner.x, -1.5f, 1e-5f);
  const glm::vec3 in_shadow(-1.0f, 0.0f, 0.0f);   // 0.5 m inside every edge, beside the box
  const glm::vec3 lit_beyond(-1.0f, 0.0f, 1.0f);  // 0.5 m past the footprint's +Z edge
  const glm::vec3 lit_front(1.2f, 0.0f, 0.0f);    // on the light's side of the box
  const View view = camera(float(width_px) / float(height_px));
  const RgbaImage image = render(scene, view, width_px, height_px);

  const float cos_theta = glm::dot(glm::vec3(0.0f, 1.0f, 0.0f), -travel);  // cos 45°
  const float lit_linear = ground_albedo * (ambient + light_level * cos_theta);
  const float shadow_linear = ground_albedo * ambient;
  EXPECT_NEAR(red_at(image, view, lit_beyond), srgb_code(lit_linear), 2);
  EXPECT_NEAR(red_at(image, view, lit_front), srgb_code(lit_linear), 2);
  EXPECT_NEAR(red_at(image, view, in_shadow), srgb_code(shadow_linear), 2);
  // The same as a ratio of linear values: ambient / (ambient + colour·cosθ) ≈ 0.26.
  auto linear = [](int code) {
    const float e = float(code) / 255.0f;
    return e <= 0.04045f ? e / 12.92f : std::pow((e + 0.055f) / 1.055f, 2.4f);
  };
  EXPECT_NEAR(linear(red_at(image, view, in_shadow)) / linear(red_at(image, view, lit_beyond)),
              ambient / (ambient + light_level * cos_theta), 0.02);
  // No acne: the lit ground is one even shade across a 20 cm patch.
  for (float dx = -0.1f; dx <= 0.1f; dx += 0.02f)
    EXPECT_NEAR(red_at(image, view, lit_front + glm::vec3(dx, 0.0f, dx)), srgb_code(lit_linear), 2) << dx;
}

TEST_F(ShadowPixels, TheLightCanCastNone) {
  const View view = camera(float(width_px) / float(height_px));
  const RgbaImage image = render(box_on_ground(false), view, width_px, height_px);
  const float lit_linear = ground_albedo * (ambient + light_level * std::sqrt(0.5f));
  EXPECT_NEAR(red_at(image, view, {-1.0f, 0.0f, 0.0f}), srgb_code(lit_linear), 2);
}

TEST_F(ShadowPixels, TheSkinnedArmCastsOnTheGround) {
  // The test avatar's left arm (a tube along +X at y = 1.5, skinned on the GPU through a 300-joint
  // skin) under a light straight down: its shadow on the ground is the strip below it.
  Scene scene = box_on_ground(true);
  scene.instances.pop_back();  // no box
  scene.light.direction_world = glm::vec3(0.0f, -1.0f, 0.0f);
  scene.avatars.push_back({renderer->add_avatar(load_test_avatar()), {}});
  View view;
  view.world_from_view = look_at({0.45f, 2.5f, 1.5f}, {0.45f, 0.0f, 0.0f});
  view.fov = symmetric_fov(glm::radians(50.0f), float(width_px) / float(height_px));
  const RgbaImage image = render(scene, view, width_px, height_px);
  const int below_arm = red_at(image, view, {0.35f, 0.0f, 0.0f});  // between shoulder and elbow
  const int beside_arm = red_at(image, view, {0.35f, 0.0f, 0.3f});
  EXPECT_NEAR(below_arm, srgb_code(ground_albedo * ambient), 2);
  EXPECT_NEAR(beside_arm, srgb_code(ground_albedo * (ambient + light_level)), 2);
}

TEST_F(ShadowPixels, MaskedTexelsUnderTheCutoffCastNothing) {
  // The same arm with its material alphaMode MASK: at alpha 0.3 under a cutoff of 0.5 it is cut
  // out, so its strip on the ground is lit; at 0.7 it is drawn and casts as before.
  Scene scene = box_on_ground(true);
  scene.instances.pop_back();
  scene.light.direction_world = glm::vec3(0.0f, -1.0f, 0.0f);
  avatar::AvatarModel model = load_test_avatar();
  avatar::Material& arm = model.materials.at(0);
  arm.alpha_mode = avatar::AlphaMode::mask;
  arm.alpha_cutoff = 0.5f;
  View view;
  view.world_from_view = look_at({0.45f, 2.5f, 1.5f}, {0.45f, 0.0f, 0.0f});
  view.fov = symmetric_fov(glm::radians(50.0f), float(width_px) / float(height_px));
  const auto below_arm = [&](float alpha) {
    arm.base_color_factor.a = alpha;
    scene.avatars = {{renderer->add_avatar(model), {}}};
    return red_at(render(scene, view, width_px, height_px), view, {0.35f, 0.0f, 0.0f});
  };
  EXPECT_NEAR(below_arm(0.3f), srgb_code(ground_albedo * (ambient + light_level)), 2) << "cut out: no shadow";
  EXPECT_NEAR(below_arm(0.7f), srgb_code(ground_albedo * ambient), 2) << "kept: its shadow";
}

}  // namespace
}  // namespace mesen::render::test
