// The show's outputs on an avatar (face_from_show.hpp), on the bundled host: the gaze's head
// turn where the head bone then points, the eyes' mean angle on the lookAt, lids as blink, and
// visemes as the mouth expressions.
#include "mesen/show/face_from_show.hpp"

#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "bundled_host.hpp"
#include "mesen/avatar/load.hpp"

namespace mesen::show {
namespace {

using avatar::HumanoidBone;

const avatar::AvatarModel& host() { return test::bundled_host(); }

// Where the head's forward (+Z of the model frame at rest) points once posed, in the model frame.
glm::vec3 head_forward(const avatar::AvatarPose& pose) {
  const avatar::EvaluatedPose evaluated = avatar::evaluate_pose(host(), pose);
  const avatar::EvaluatedPose rest = avatar::evaluate_pose(host(), {});
  const size_t head = static_cast<size_t>(host().humanoid.node(HumanoidBone::head));
  // The head's rotation from rest, applied to the model's forward.
  const glm::mat3 turned = glm::mat3(evaluated.model_from_node[head]) * glm::inverse(glm::mat3(rest.model_from_node[head]));
  return glm::normalize(turned * glm::vec3(0.0f, 0.0f, 1.0f));
}

TEST(FaceFromShow, TheHeadTurnsByTheGazesYawAndPitchOverNeckAndHead) {
  gaze::GazeOutput out;
  out.head_yaw_deg = 30.0;
  avatar::AvatarPose pose;
  apply_gaze(out, host(), pose);
  const glm::vec3 f = head_forward(pose);
  EXPECT_NEAR(glm::degrees(std::atan2(f.x, f.z)), 30.0f, 0.5f) << "toward +X, the avatar's left";
  EXPECT_NEAR(f.y, 0.0f, 1e-3f);
  ASSERT_TRUE(pose.bone_rotations[size_t(HumanoidBone::neck)].has_value()) << "the neck takes its share";

  out.head_yaw_deg = 0.0;
  out.head_pitch_deg = 15.0;
  avatar::AvatarPose up;
  apply_gaze(out, host(), up);
  EXPECT_NEAR(glm::degrees(std::asin(head_forward(up).y)), 15.0f, 0.5f) << "pitch + looks up";
}

TEST(FaceFromShow, AYawAndPitchTogetherPointTheHeadThereWithinADegree) {
  // Neck and head each take their share of both angles; composed, the two turns are not exactly
  // one turn by the whole angles, but close.
  gaze::GazeOutput out;
  out.head_yaw_deg = 30.0;
  out.head_pitch_deg = 15.0;
  avatar::AvatarPose pose;
  apply_gaze(out, host(), pose);
  const glm::vec3 f = head_forward(pose);
  EXPECT_NEAR(glm::degrees(std::atan2(f.x, f.z)), 30.0f, 1.0f);
  EXPECT_NEAR(glm::degrees(std::asin(f.y)), 15.0f, 1.0f);
}

TEST(FaceFromShow, TheTurnComesOnTopOfTheSeatedPose) {
  avatar::AvatarPose pose;
  pose.set_rotation(HumanoidBone::head, glm::angleAxis(glm::radians(10.0f), glm::vec3(0.0f, 1.0f, 0.0f)));
  gaze::GazeOutput out;
  out.head_yaw_deg = 20.0;
  apply_gaze(out, host(), pose);
  const glm::vec3 f = head_forward(pose);
  EXPECT_NEAR(glm::degrees(std::atan2(f.x, f.z)), 30.0f, 0.5f);
}

TEST(FaceFromShow, EyesTakeTheMeanOfBothAndLidsTheCloserOfBlinkAndClosure) {
  gaze::GazeOutput out;
  out.left_eye = {12.0, -4.0};
  out.right_eye = {8.0, -6.0};
  out.eyelid_closure = 0.4;
  avatar::AvatarPose pose;
  pose.expression_weights["blink"] = 0.7f;
  apply_gaze(out, host(), pose);
  ASSERT_TRUE(pose.look.has_value());
  EXPECT_FLOAT_EQ(pose.look->yaw_deg, 10.0f);
  EXPECT_FLOAT_EQ(pose.look->pitch_deg, -5.0f);
  EXPECT_FLOAT_EQ(pose.expression_weights["blink"], 0.7f);
  out.eyelid_closure = 0.9;
  apply_gaze(out, host(), pose);
  EXPECT_FLOAT_EQ(pose.expression_weights["blink"], 0.9f);
}

TEST(FaceFromShow, VisemesBecomeTheMouthExpressions) {
  avatar::AvatarPose pose;
  apply_visemes({0.6f, 0.0f, 0.2f, 0.0f, 1.5f}, host(), pose);
  EXPECT_FLOAT_EQ(pose.expression_weights["aa"], 0.6f);
  EXPECT_FLOAT_EQ(pose.expression_weights["ou"], 0.2f);
  EXPECT_FLOAT_EQ(pose.expression_weights["oh"], 1.0f) << "clamped to 0…1";
  EXPECT_FLOAT_EQ(pose.expression_weights["ih"], 0.0f);
}

}  // namespace
}  // namespace mesen::show
