// Point and spot lights on lavapipe, from the light's own numbers: a white floor lit by one
// punctual light only (no directional light, no ambient) shows colour × cos θ / d² at each
// point, the spot's cone cuts the light off with KHR_lights_punctual's falloff, the range window
// darkens toward the range, a shadowing spot's box hides the floor under it, and a scene with too
// many lights is refused by name.
#include "mesen/render/shapes.hpp"
#include "test_scenes.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace mesen::render::test {
namespace {

constexpr uint32_t size_px = 160;
constexpr float light_height_m = 1.0f;
constexpr float light_color = 0.5f;

class PunctualLights : public RenderTest {
 protected:
  static Scene floor_lit_by(const PunctualLight& l) {
    Scene scene;
    scene.meshes.push_back(make_ground_plane(6.0f));
    scene.materials.push_back({glm::vec4(1.0f)});
    scene.instances.push_back({0, 0, glm::mat4(1.0f)});
    scene.light.color = glm::vec3(0.0f);
    scene.light.ambient = glm::vec3(0.0f);
    scene.light.casts_shadows = false;
    scene.punctual_lights.push_back(l);
    return scene;
  }
  static PunctualLight overhead() {
    PunctualLight l;
    l.position_world = {0.0f, light_height_m, 0.0f};
    l.color_at_1m = glm::vec3(light_color);
    return l;
  }
  static View view() {
    View v;
    v.world_from_view = look_at({0.0f, 2.5f, 2.5f}, {0.0f, 0.0f, 0.0f});
    v.fov = symmetric_fov(glm::radians(70.0f), 1.0f);
    return v;
  }
  // The floor point (y = 0) under the centre of the pixel where the floor point (x, 0, 0) lands:
  // the expected values are worked out where the pixel really samples.
  static glm::vec3 sampled_floor_point(float x_m) {
    const View v = view();
    const glm::ivec2 p = pixel_of(v, {x_m, 0.0f, 0.0f}, size_px, size_px);
    const glm::mat4 world_from_clip = glm::inverse(clip_from_view(v.fov, v.near_m, v.far_m) * view_from_world(v.world_from_view));
    const glm::vec2 ndc = (glm::vec2(p) + 0.5f) / float(size_px) * 2.0f - 1.0f;
    const glm::vec4 near_h = world_from_clip * glm::vec4(ndc, 0.0f, 1.0f), far_h = world_from_clip * glm::vec4(ndc, 1.0f, 1.0f);
    const glm::vec3 a = glm::vec3(near_h) / near_h.w, b = glm::vec3(far_h) / far_h.w;
    return a + (b - a) * (a.y / (a.y - b.y));
  }
  // What a white floor point shows under the overhead light, before any cone or window.
  static float expected_linear(const glm::vec3& floor_m) {
    const glm::vec3 to_light = glm::vec3(0.0f, light_height_m, 0.0f) - floor_m;
    const float d2 = glm::dot(to_light, to_light);
    return light_color * (light_height_m / std::sqrt(d2)) / d2;
  }
  static float angle_from_below_rad(const glm::vec3& floor_m) { return std::atan2(glm::length(glm::vec2(floor_m.x, floor_m.z)), light_height_m); }
  int red_at(const RgbaImage& image, float x_m) const {
    const glm::ivec2 p = pixel_of(view(), {x_m, 0.0f, 0.0f}, size_px, size_px);
    return image.pixel(uint32_t(p.x), uint32_t(p.y))[0];
  }
};

TEST_F(PunctualLights, APointLightFallsOffWithTheInverseSquareAndTheCosine) {
  const RgbaImage image = render(floor_lit_by(overhead()), view(), size_px, size_px);
  for (const float x_m : {0.0f, 0.5f, 1.0f, 2.0f})
    EXPECT_NEAR(red_at(image, x_m), srgb_code(expected_linear(sampled_floor_point(x_m))), 2) << "at x = " << x_m << " m";
}

TEST_F(PunctualLights, ASpotLightsInsideItsInnerConeAndNothingOutsideItsOuterCone) {
  PunctualLight spot = overhead();
  spot.spot = true;
  spot.beam_world = {0.0f, -1.0f, 0.0f};
  spot.inner_cone_rad = glm::radians(20.0f);
  spot.outer_cone_rad = glm::radians(30.0f);
  const RgbaImage image = render(floor_lit_by(spot), view(), size_px, size_px);
  const float inside_m = std::tan(glm::radians(10.0f)), between_m = std::tan(glm::radians(25.0f));
  const float outside_m = std::tan(glm::radians(35.0f));
  EXPECT_NEAR(red_at(image, inside_m), srgb_code(expected_linear(sampled_floor_point(inside_m))), 2);
  const glm::vec3 between = sampled_floor_point(between_m);
  const float theta = angle_from_below_rad(between);
  ASSERT_GT(theta, glm::radians(20.0f));
  ASSERT_LT(theta, glm::radians(30.0f));
  const float t = (std::cos(theta) - std::cos(glm::radians(30.0f))) / (std::cos(glm::radians(20.0f)) - std::cos(glm::radians(30.0f)));
  EXPECT_NEAR(red_at(image, between_m), srgb_code(expected_linear(between) * t * t), 2);
  EXPECT_EQ(red_at(image, outside_m), 0);
  EXPECT_EQ(red_at(image, -outside_m), 0);
}

TEST_F(PunctualLights, TheRangeWindowDarkensTowardTheRangeAndEndsThere) {
  PunctualLight ranged = overhead();
  ranged.range_m = 1.5f;
  const RgbaImage image = render(floor_lit_by(ranged), view(), size_px, size_px);
  const glm::vec3 at = sampled_floor_point(0.8f);
  const float r2 = (glm::dot(at, at) + light_height_m * light_height_m) / (1.5f * 1.5f);
  const float window = (1.0f - r2 * r2) * (1.0f - r2 * r2);
  EXPECT_NEAR(red_at(image, 0.8f), srgb_code(expected_linear(at) * window), 2);
  EXPECT_EQ(red_at(image, 1.2f), 0) << "past the range (√(1.2² + 1) > 1.5 m)";
}

TEST_F(PunctualLights, AShadowingSpotsCasterHidesTheFloorBelowIt) {
  PunctualLight spot = overhead();
  spot.position_world.y = 2.0f;
  spot.color_at_1m = glm::vec3(2.0f);
  spot.spot = true;
  spot.beam_world = {0.0f, -1.0f, 0.0f};
  spot.inner_cone_rad = glm::radians(40.0f);
  spot.outer_cone_rad = glm::radians(50.0f);
  spot.casts_shadows = true;
  Scene scene = floor_lit_by(spot);
  // A 40 cm box held 1 m up, off to +X: its shadow lands on the floor twice as far out.
  scene.meshes.push_back(make_box(glm::vec3(0.4f)));
  scene.instances.push_back({1, 0, glm::translate(glm::mat4(1.0f), {0.5f, 1.0f, 0.0f})});
  const RgbaImage with_shadow = render(scene, view(), size_px, size_px);
  scene.punctual_lights[0].casts_shadows = false;
  const RgbaImage without = render(scene, view(), size_px, size_px);
  // The floor under the box's shadow centre (x = 1 m): dark with the shadow, lit without; the
  // floor under the light (x = 0, beside the box's shadow) lit either way.
  EXPECT_EQ(red_at(with_shadow, 1.0f), 0);
  EXPECT_GT(red_at(without, 1.0f), 100);
  EXPECT_NEAR(red_at(with_shadow, 0.0f), red_at(without, 0.0f), 1);
  EXPECT_GT(red_at(with_shadow, 0.0f), 150);
  // Two casters (the spot and the directional light) are refused by name.
  scene.punctual_lights[0].casts_shadows = true;
  scene.light.casts_shadows = true;
  try {
    renderer->set_scene(scene);
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("both cast shadows"), std::string::npos) << e.what();
  }
}

TEST_F(PunctualLights, MoreLightsThanTheLimitAreRefusedByName) {
  Scene scene = floor_lit_by(overhead());
  scene.punctual_lights.resize(max_punctual_lights + 1, overhead());
  try {
    renderer->set_scene(scene);
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("9 punctual lights, at most 8"), std::string::npos) << e.what();
  }
  scene.punctual_lights.resize(1);
  renderer->set_scene(scene);
  OffscreenTarget target(*device, {size_px, size_px, VK_SAMPLE_COUNT_1_BIT});
  const ViewTarget vt{view(), &target};
  EXPECT_EQ(renderer->render({&vt, 1}), VK_SUCCESS) << "the renderer goes on after a refused scene";
  EXPECT_EQ(renderer->finish(), VK_SUCCESS);
}

}  // namespace
}  // namespace mesen::render::test
