// How a scene's lights fill shaders/light.glsl's block (light_uniforms.hpp): the spot's cone
// terms, the count, which light casts the shadows, and each bad light refused naming its index.
#include "light_uniforms.hpp"

#include <glm/gtc/constants.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace mesen::render {
namespace {

std::string refusal(const PunctualLight& bad) {
  const std::vector<PunctualLight> lights = {PunctualLight{}, bad};
  try {
    light_uniforms({}, lights, {}, {}, 1024);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(LightUniforms, ASpotCarriesItsBeamAndConeTerms) {
  PunctualLight spot;
  spot.spot = true;
  spot.position_world = {1.0f, 2.0f, 3.0f};
  spot.beam_world = {0.0f, -2.0f, 0.0f};
  spot.inner_cone_rad = 0.2f;
  spot.outer_cone_rad = 0.5f;
  spot.range_m = 7.0f;
  const std::vector<PunctualLight> lights = {PunctualLight{}, spot};
  const LightUniforms u = light_uniforms({}, lights, {}, {}, 1024);
  EXPECT_EQ(u.punctual_count.x, 2u);
  EXPECT_EQ(u.punctual[0].beam_spot.w, 0.0f) << "a point light";
  EXPECT_EQ(u.punctual[1].position_range, glm::vec4(1.0f, 2.0f, 3.0f, 7.0f));
  EXPECT_EQ(u.punctual[1].beam_spot, glm::vec4(0.0f, -1.0f, 0.0f, 1.0f)) << "the beam made unit length";
  EXPECT_FLOAT_EQ(u.punctual[1].cone.x, std::cos(0.5f));
  EXPECT_FLOAT_EQ(u.punctual[1].cone.y, 1.0f / (std::cos(0.2f) - std::cos(0.5f)));
}

TEST(LightUniforms, TheDirectionalLightAndItsShadowSwitch) {
  DirectionalLight light;
  light.color = {0.5f, 0.6f, 0.7f};
  light.casts_shadows = false;
  ShadowProjection shadow;
  shadow.texel_m = 0.01f;
  const LightUniforms u = light_uniforms(light, {}, shadow_caster(light, {}), shadow, 2048);
  EXPECT_EQ(u.color, glm::vec4(0.5f, 0.6f, 0.7f, 0.0f));
  EXPECT_EQ(u.shadow.z, 0.0f);
  EXPECT_FLOAT_EQ(u.shadow.y, 1.0f / 2048.0f);
  EXPECT_EQ(u.punctual_count.x, 0u);
}

TEST(LightUniforms, BadLightsAreRefusedNamingTheLight) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  PunctualLight l;
  l.position_world.x = nan;
  EXPECT_EQ(refusal(l), "punctual light 1: its position is not finite");
  l = {};
  l.color_at_1m = {1.0f, -1.0f, 0.0f};
  EXPECT_EQ(refusal(l), "punctual light 1: its colour must be finite and not negative");
  l = {};
  l.range_m = -2.0f;
  EXPECT_NE(refusal(l).find("punctual light 1: range -2"), std::string::npos);
  l = {};
  l.spot = true;
  l.beam_world = glm::vec3(0.0f);
  EXPECT_EQ(refusal(l), "punctual light 1: a spot whose beam is not a direction");
  l.beam_world = {0.0f, 0.0f, -1.0f};
  l.inner_cone_rad = 0.6f;
  l.outer_cone_rad = 0.5f;
  EXPECT_NE(refusal(l).find("expected 0 ≤ inner < outer ≤ π/2"), std::string::npos);
  l.inner_cone_rad = 0.1f;
  l.outer_cone_rad = 2.0f;
  EXPECT_NE(refusal(l).find("expected 0 ≤ inner < outer ≤ π/2"), std::string::npos);
}

TEST(LightUniforms, OneLightCastsTheShadowsTheDirectionalOrASpot) {
  DirectionalLight directional;  // casts shadows unless told not to
  std::vector<PunctualLight> lights(3);
  for (PunctualLight& l : lights) l.spot = true;
  EXPECT_EQ(shadow_caster(directional, lights).kind, ShadowCaster::Kind::directional);
  directional.casts_shadows = false;
  EXPECT_EQ(shadow_caster(directional, lights).kind, ShadowCaster::Kind::none);
  lights[2].casts_shadows = true;
  const ShadowCaster caster = shadow_caster(directional, lights);
  EXPECT_EQ(caster.kind, ShadowCaster::Kind::spot);
  EXPECT_EQ(caster.spot, 2u);
  EXPECT_EQ(light_uniforms(directional, lights, caster, {}, 1024).shadow.w, 3.0f) << "light index + 1";
  EXPECT_EQ(light_uniforms(directional, lights, caster, {}, 1024).shadow.z, 1.0f);

  lights[0].casts_shadows = true;
  try {
    shadow_caster(directional, lights);
    ADD_FAILURE() << "two shadowing spots accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "punctual light 2 and punctual light 0 both cast shadows: the renderer has one shadow map");
  }
  lights[0].casts_shadows = false;
  directional.casts_shadows = true;
  EXPECT_THROW(shadow_caster(directional, lights), std::invalid_argument) << "a spot and the directional light";
  directional.casts_shadows = false;
  lights[2].spot = false;
  try {
    shadow_caster(directional, lights);
    ADD_FAILURE() << "a shadowing point light accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("punctual light 2: a point light cannot cast shadows"), std::string::npos) << e.what();
  }
}

TEST(LightUniforms, MoreThanEightLightsAreRefused) {
  const std::vector<PunctualLight> lights(max_punctual_lights + 1);
  EXPECT_THROW(light_uniforms({}, lights, {}, {}, 1024), std::invalid_argument);
}

}  // namespace
}  // namespace mesen::render
