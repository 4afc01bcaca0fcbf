// A seated avatar: hips on the anchor, facing the anchor's +Z, thighs forward and shins down,
// checked against the avatar's own rest bone lengths (not against the code's output).
#include "mesen/show/seating.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "bundled_host.hpp"
#include "mesen/avatar/load.hpp"

namespace mesen::show {
namespace {

using avatar::HumanoidBone;

const avatar::AvatarModel& host() { return test::bundled_host(); }

glm::vec3 node_position(const glm::mat4& world_from_model, const avatar::EvaluatedPose& e, int node) {
  return glm::vec3(world_from_model * e.model_from_node[size_t(node)][3]);
}

// A seat 2 m out along −X, turned 90° to face +X.
const glm::mat4 world_from_seat_hips =
    glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(-2.0f, 0.55f, 1.0f)), glm::radians(90.0f), glm::vec3(0, 1, 0));

TEST(Seating, HipsLandOnTheAnchorAndTheAvatarFacesItsPlusZ) {
  const avatar::AvatarModel& m = host();
  avatar::AvatarPose pose;
  pose.world_from_model = world_from_model_at_seat(m, world_from_seat_hips);
  add_seated_pose(pose);
  const avatar::EvaluatedPose e = avatar::evaluate_pose(m, pose);
  const glm::vec3 hips = node_position(pose.world_from_model, e, m.humanoid.node(HumanoidBone::hips));
  EXPECT_NEAR(glm::distance(hips, glm::vec3(-2.0f, 0.55f, 1.0f)), 0.0f, 1e-5f);
  // The avatar's forward (+Z of its model frame) is the anchor's +Z: world +X here.
  const glm::vec3 forward = glm::vec3(pose.world_from_model * glm::vec4(0, 0, 1, 0));
  EXPECT_NEAR(glm::distance(forward, glm::vec3(1, 0, 0)), 0.0f, 1e-5f);
}

TEST(Seating, ThighsPointForwardAndShinsHangDown) {
  const avatar::AvatarModel& m = host();
  const std::vector<glm::mat4> rest = avatar::rest_model_from_node(m);
  const int hip = m.humanoid.node(HumanoidBone::leftUpperLeg), knee = m.humanoid.node(HumanoidBone::leftLowerLeg),
            ankle = m.humanoid.node(HumanoidBone::leftFoot);
  const float thigh_m = glm::distance(glm::vec3(rest[size_t(hip)][3]), glm::vec3(rest[size_t(knee)][3]));
  const float shin_m = glm::distance(glm::vec3(rest[size_t(knee)][3]), glm::vec3(rest[size_t(ankle)][3]));

  avatar::AvatarPose pose;
  pose.world_from_model = world_from_model_at_seat(m, world_from_seat_hips);
  add_seated_pose(pose);
  const avatar::EvaluatedPose e = avatar::evaluate_pose(m, pose);
  const glm::vec3 p_hip = node_position(pose.world_from_model, e, hip), p_knee = node_position(pose.world_from_model, e, knee),
                  p_ankle = node_position(pose.world_from_model, e, ankle);
  // The rest legs hang straight down (a VRM T-pose), so the posed thigh is its rest length
  // along the seat's forward (world +X) and the shin its rest length straight down; 2 cm for a
  // knee joint a little off the leg's line.
  EXPECT_NEAR(glm::distance(p_knee - p_hip, glm::vec3(thigh_m, 0, 0)), 0.0f, 0.02f);
  EXPECT_NEAR(glm::distance(p_ankle - p_knee, glm::vec3(0, -shin_m, 0)), 0.0f, 0.02f);
}

TEST(Seating, AnAvatarWithoutHipsIsRefusedNamingIt) {
  avatar::AvatarModel m;
  m.source = "no-bones.glb";
  try {
    world_from_model_at_seat(m, glm::mat4(1.0f));
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("avatar 'no-bones.glb': it has no hips bone"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mesen::show
