// The bundled set's anchors as assets/set/README.md describes them: two seats 1.4 m apart on the
// stage, each turned 35° from face-to-face toward the audience (+Z), hips at the seat cushion.
#include "mesen/show/studio_set.hpp"

#include <cmath>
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

TEST(StudioSet, TheLightComesFromAboveTheAudienceSide) {
  const StudioSet set = load_studio_set(set_path);
  EXPECT_LT(set.light.travel_world.y, -0.5f);
  EXPECT_LT(set.light.travel_world.z, 0.0f);  // from the front truss toward the back
  EXPECT_NEAR(glm::length(set.light.travel_world), 1.0f, 1e-5f);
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
    studio_set_from_model(model_with_nodes({{"seat_b", -1}, {"seat_b_hips", 0}}), {});
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("set file 'made-up.glb': no node 'seat_a'"), std::string::npos) << e.what();
  }
}

TEST(StudioSet, ASeatWithoutItsHipsAnchorIsRefused) {
  try {
    studio_set_from_model(model_with_nodes({{"seat_a", -1}, {"seat_b", -1}, {"seat_b_hips", 1}}), {});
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

}  // namespace
}  // namespace mesen::show
