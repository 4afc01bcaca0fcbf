// The bundled set's anchors as assets/set/README.md describes them: two seats 1.4 m apart on the
// stage, each turned 35° from face-to-face toward the audience (+Z), hips at the seat cushion.
#include "mesen/show/studio_set.hpp"

#include <cmath>
#include <fstream>
#include <stdexcept>

#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

namespace mesen::show {
namespace {

const std::string set_path = std::string(MESEN_ASSETS_DIR) + "/set/studio.glb";

TEST(StudioSet, SeatsAre1Point4MetresApartFacingEachOtherTurned35DegreesToTheAudience) {
  const StudioSet set = load_studio_set(set_path);
  const glm::vec3 a = set.world_from_seat_hips[0][3], b = set.world_from_seat_hips[1][3];
  // The hips sit a couple of centimetres behind the seat's centre: within 5 cm of ±0.7 m.
  EXPECT_NEAR(a.x, -0.7f, 0.05f);
  EXPECT_NEAR(b.x, 0.7f, 0.05f);
  EXPECT_GT(a.y, 0.4f);  // on a cushion above the stage, not on the floor
  EXPECT_LT(a.y, 1.0f);
  EXPECT_NEAR(a.y, b.y, 1e-5f);
  const glm::vec3 forward_a = set.world_from_seat_hips[0][2], forward_b = set.world_from_seat_hips[1][2];
  const float cos35 = std::cos(glm::radians(35.0f));
  EXPECT_NEAR(glm::dot(forward_a, glm::vec3(1, 0, 0)), cos35, 1e-3f);   // toward the partner …
  EXPECT_NEAR(glm::dot(forward_b, glm::vec3(-1, 0, 0)), cos35, 1e-3f);
  EXPECT_GT(forward_a.z, 0.5f);  // … turned toward the audience
  EXPECT_GT(forward_b.z, 0.5f);
  EXPECT_NEAR(glm::length(glm::vec3(set.world_from_seat_hips[0][1]) - glm::vec3(0, 1, 0)), 0.0f, 1e-4f);  // upright
}

TEST(StudioSet, CameraNodesCarryTheirGltfFieldOfView) {
  const StudioSet set = load_studio_set(set_path);
  ASSERT_EQ(set.cameras.size(), 4u);
  EXPECT_EQ(set.cameras[0].node_name, "camera_wide");
  // tools/asset_generator/studio.cpp gives the wide shot 40° and the close-ups 18° vertically.
  EXPECT_NEAR(set.cameras[0].yfov_rad, glm::radians(40.0f), 1e-4f);
  EXPECT_EQ(set.cameras[2].node_name, "camera_closeup_a");
  EXPECT_NEAR(set.cameras[2].yfov_rad, glm::radians(18.0f), 1e-4f);
}

const SetLight* light_named(const StudioSet& set, const std::string& name) {
  for (const SetLight& l : set.lights)
    if (l.source.node_name == name) return &l;
  return nullptr;
}

TEST(StudioSet, SixLightsFromTheFileWithTheirTypesAndUnits) {
  const StudioSet set = load_studio_set(set_path);
  ASSERT_EQ(set.lights.size(), 6u);
  const SetLight* key = light_named(set, "key_light_a");
  ASSERT_NE(key, nullptr);
  EXPECT_EQ(key->source.type, SetLightSource::Type::spot);
  // tools/asset_generator/studio.cpp: 900 cd, a 22° outer cone, the inner 0.6 of it.
  EXPECT_FLOAT_EQ(key->source.intensity, 900.0f);
  EXPECT_NEAR(key->source.outer_cone_rad, glm::radians(22.0f), 1e-4f);
  EXPECT_NEAR(key->source.inner_cone_rad, 0.6f * glm::radians(22.0f), 1e-4f);
  const SetLight* house = light_named(set, "house_light");
  ASSERT_NE(house, nullptr);
  EXPECT_EQ(house->source.type, SetLightSource::Type::directional);
  EXPECT_LT(house->beam_world().y, -0.5f);  // from above
}

const std::string three_seat_set_path = std::string(MESEN_ASSETS_DIR) + "/set/studio_three.glb";

TEST(StudioSet, TheThreeSeatSetHasThreeSeats) {
  EXPECT_EQ(load_studio_set(set_path).seats(), 2);
  const StudioSet set = load_studio_set(three_seat_set_path);
  ASSERT_EQ(set.seats(), 3);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(glm::length(glm::vec3(set.world_from_seat_hips[size_t(k)][1]) - glm::vec3(0, 1, 0)), 0.0f, 1e-4f)
        << "seat " << k << " upright";
  EXPECT_EQ(seat_node_name(2), "seat_c");
}

TEST(StudioSet, EachKeyLightsBeamPassesThroughItsSeatsHead) {
  for (const std::string& path : {set_path, three_seat_set_path})
  for (int seat = 0; seat < load_studio_set(path).seats(); ++seat) {
    const StudioSet set = load_studio_set(path);
    const SetLight* key = light_named(set, "key_light_" + seat_node_name(seat).substr(5));
    ASSERT_NE(key, nullptr);
    // A seated head: some 60 cm above the hips.
    const glm::vec3 head = glm::vec3(set.world_from_seat_hips[size_t(seat)][3]) + glm::vec3(0.0f, 0.6f, 0.0f);
    const glm::vec3 to_head = head - key->position_world();
    const float off_axis = glm::length(glm::cross(to_head, key->beam_world()));  // beam is unit length
    EXPECT_LT(off_axis, 0.3f) << "seat " << seat;
    EXPECT_GT(glm::dot(to_head, key->beam_world()), 0.0f) << "the head is in front of the light";
    EXPECT_GT(key->position_world().z, head.z + 1.0f) << "keys hang on the front truss, on the audience side";
  }
}

avatar::AvatarModel model_with_nodes(std::vector<std::pair<std::string, int>> name_and_parent) {
  avatar::AvatarModel model;
  model.source = "made-up.glb";
  for (const auto& [name, parent] : name_and_parent) {
    avatar::Node n;
    n.name = name;
    n.parent = parent;
    model.nodes.push_back(n);
  }
  for (size_t k = 0; k < model.nodes.size(); ++k) {
    const int p = model.nodes[k].parent;
    if (p < 0) model.scene_roots.push_back(int(k));
    else model.nodes[size_t(p)].children.push_back(int(k));
    model.node_order.push_back(int(k));
  }
  return model;
}

TEST(StudioSet, ASetWithoutSeatAIsRefusedNamingTheNode) {
  try {
    studio_set_from_model(model_with_nodes({{"seat_b", -1}, {"seat_b_hips", 0}}), SetFileExtras{});
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("set file 'made-up.glb': no node 'seat_a'"), std::string::npos) << e.what();
  }
}

TEST(StudioSet, SeatsGoOnAsLongAsTheFileNamesThem) {
  const StudioSet set = studio_set_from_model(
      model_with_nodes({{"seat_a", -1}, {"seat_a_hips", 0}, {"seat_b", -1}, {"seat_b_hips", 2}, {"seat_c", -1},
                        {"seat_c_hips", 4}, {"seat_e", -1}, {"seat_e_hips", 6}}),
      SetFileExtras{});
  EXPECT_EQ(set.seats(), 3);  // seat_e after a missing seat_d is not a seat
}

TEST(StudioSet, ASeatWithoutItsHipsAnchorIsRefused) {
  try {
    studio_set_from_model(model_with_nodes({{"seat_a", -1}, {"seat_b", -1}, {"seat_b_hips", 1}}), SetFileExtras{});
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("node 'seat_a' has no child 'seat_a_hips'"), std::string::npos) << e.what();
  }
}

TEST(StudioSet, AMissingFileIsNamed) {
  EXPECT_THROW(
      {
        try {
          load_studio_set("/nonexistent/set.glb");
        } catch (const std::exception& e) {
          EXPECT_NE(std::string(e.what()).find("/nonexistent/set.glb"), std::string::npos) << e.what();
          throw;
        }
      },
      std::exception);
}

// A .gltf whose only node holds KHR_lights_punctual light 0, given as this JSON text.
std::string refusal_of_light(const std::string& light_json) {
  const std::string path = ::testing::TempDir() + "/set_with_one_light.gltf";
  std::ofstream(path) << R"({"asset":{"version":"2.0"},"nodes":[{"name":"lamp","extensions":{"KHR_lights_punctual":{"light":0}}}],)"
                      << R"("extensions":{"KHR_lights_punctual":{"lights":[)" << light_json << "]}}}";
  try {
    read_set_file_extras(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(StudioSet, BadLightsInTheFileAreRefusedNamingTheNodeAndTheProblem) {
  EXPECT_NE(refusal_of_light(R"({"type":"laser"})").find("light 0 of node 'lamp': type 'laser', expected directional, point or spot"),
            std::string::npos);
  EXPECT_NE(refusal_of_light(R"({"type":"point","intensity":"bright"})").find("'intensity' is not a number"), std::string::npos);
  EXPECT_NE(refusal_of_light(R"({"type":"point","intensity":-3})").find("a negative intensity"), std::string::npos);
  EXPECT_NE(refusal_of_light(R"({"type":"point","color":[1,0]})").find("'color' is not three numbers"), std::string::npos);
  EXPECT_NE(refusal_of_light(R"({"type":"spot","spot":{"innerConeAngle":0.5,"outerConeAngle":0.4}})").find("expected 0 ≤ inner < outer ≤ π/2"),
            std::string::npos);
  EXPECT_NE(refusal_of_light(R"({"type":"point","range":1e300})").find("'range' is not finite"), std::string::npos);
  EXPECT_EQ(refusal_of_light(R"({"type":"spot","intensity":5})"), "(accepted)") << "KHR's defaults fill in the rest";
}

TEST(StudioSet, ANodeNamingALightThatIsNotThereIsRefused) {
  const std::string path = ::testing::TempDir() + "/set_with_no_lights.gltf";
  std::ofstream(path) << R"({"asset":{"version":"2.0"},"nodes":[{"name":"lamp","extensions":{"KHR_lights_punctual":{"light":3}}}],)"
                      << R"("extensions":{"KHR_lights_punctual":{"lights":[]}}})";
  try {
    read_set_file_extras(path);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("node 'lamp' names a KHR_lights_punctual light that is not there"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace mesen::show
