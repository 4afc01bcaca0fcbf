// The set's lights as the renderer's (set_lighting.hpp): candela and lux through the exposure,
// spots keeping their beam and cones, one directional light, the brightest kept past the limit.
#include "showrender/set_lighting.hpp"

#include <gtest/gtest.h>

#include <string>

namespace mesen::app {
namespace {

show::SetLight light(const std::string& name, show::SetLightSource::Type type, float intensity, const glm::vec3& at_m) {
  show::SetLight l;
  l.source.node_name = name;
  l.source.type = type;
  l.source.intensity = intensity;
  l.source.color = {1.0f, 0.5f, 0.25f};
  l.source.inner_cone_rad = 0.1f;
  l.source.outer_cone_rad = 0.3f;
  l.world_from_light[3] = glm::vec4(at_m, 1.0f);
  return l;
}

TEST(SetLighting, CandelaBecomeColourAtOneMetreThroughTheExposure) {
  show::StudioSet set;
  set.lights.push_back(light("spot", show::SetLightSource::Type::spot, 700.0f, {1.0f, 3.0f, 2.0f}));
  render::Scene scene;
  light_the_set(set, scene);
  ASSERT_EQ(scene.punctual_lights.size(), 1u);
  const render::PunctualLight& p = scene.punctual_lights[0];
  EXPECT_TRUE(p.spot);
  EXPECT_EQ(p.position_world, glm::vec3(1.0f, 3.0f, 2.0f));
  EXPECT_EQ(p.beam_world, glm::vec3(0.0f, 0.0f, -1.0f)) << "a light node shines down its −Z";
  EXPECT_FLOAT_EQ(p.color_at_1m.r, 700.0f * scene_units_per_lux);
  EXPECT_FLOAT_EQ(p.color_at_1m.g, 0.5f * 700.0f * scene_units_per_lux);
  EXPECT_FLOAT_EQ(p.outer_cone_rad, 0.3f);
  EXPECT_EQ(scene.light.color, glm::vec3(0.0f)) << "no directional light in the set: none in the scene";
  EXPECT_FALSE(scene.light.casts_shadows);
}

TEST(SetLighting, TheFirstDirectionalLightIsTheScenesDirectionalLight) {
  show::StudioSet set;
  set.lights.push_back(light("house", show::SetLightSource::Type::directional, 14.0f, {}));
  set.lights.push_back(light("second", show::SetLightSource::Type::directional, 1000.0f, {}));
  render::Scene scene;
  light_the_set(set, scene);
  EXPECT_TRUE(scene.punctual_lights.empty());
  EXPECT_FLOAT_EQ(scene.light.color.r, 14.0f * scene_units_per_lux);
  EXPECT_EQ(scene.light.direction_world, glm::vec3(0.0f, 0.0f, -1.0f));
}

TEST(SetLighting, PastTheRenderersLimitTheBrightestLightsAreKept) {
  show::StudioSet set;
  for (int i = 0; i < 10; ++i)
    set.lights.push_back(light("point " + std::to_string(i), show::SetLightSource::Type::point, float(i + 1), {float(i), 0.0f, 0.0f}));
  render::Scene scene;
  light_the_set(set, scene);
  ASSERT_EQ(scene.punctual_lights.size(), render::max_punctual_lights);
  for (const render::PunctualLight& p : scene.punctual_lights) EXPECT_GE(p.position_world.x, 2.0f) << "the two dimmest go";
  EXPECT_FLOAT_EQ(scene.punctual_lights[0].color_at_1m.r, 10.0f * scene_units_per_lux);
}

}  // namespace
}  // namespace mesen::app
