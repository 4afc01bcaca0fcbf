// The show at a moment of the bundled conversation (show_moment.hpp): the seat that speaks then
// has its mouth open and the silent one not, heads and eyes come from the gaze, and audio that
// does not fit the seats is refused naming the file.
#include "showrender/show_moment.hpp"
#include "showrender/show_scene.hpp"

#include <gtest/gtest.h>

#include "mesen/speech/audio_file.hpp"

namespace mesen::app {
namespace {

float mouth(const avatar::AvatarPose& pose) {
  float sum = 0.0f;
  for (const char* v : {"aa", "ih", "ou", "ee", "oh"})
    if (const auto it = pose.expression_weights.find(v); it != pose.expression_weights.end()) sum += it->second;
  return sum;
}

const ShowModels& models() {
  static const ShowModels m = load_show_models(bundled_set_path(), bundled_avatar_paths());
  return m;
}

TEST(ShowMoment, TheSpeakerTalksAndTheListenerDoesNot) {
  // assets/conversation/two_mics.rttm: seat0 speaks from 3.28 s to 6.85 s, seat1 is silent then.
  PoseOptions options;
  options.moment = ShowMoment{4.5};
  const std::vector<avatar::AvatarPose> poses = seated_poses(models(), options);
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_GT(mouth(poses[0]), 0.2f);
  EXPECT_LT(mouth(poses[1]), 0.05f);
  for (const avatar::AvatarPose& pose : poses) {
    EXPECT_TRUE(pose.look.has_value()) << "the eyes follow the gaze";
    EXPECT_TRUE(pose.bone_rotations[size_t(avatar::HumanoidBone::head)].has_value()) << "and so does the head";
  }
}

TEST(ShowMoment, OptionsGoOverTheMoment) {
  PoseOptions options;
  options.moment = ShowMoment{4.5};
  options.expressions = {{"aa", 0.0f}, {"blink", 1.0f}};
  options.look_yaw_deg = 5.0f;
  const std::vector<avatar::AvatarPose> poses = seated_poses(models(), options);
  EXPECT_EQ(poses[0].expression_weights.at("aa"), 0.0f);
  EXPECT_EQ(poses[0].expression_weights.at("blink"), 1.0f);
  EXPECT_EQ(poses[0].look->yaw_deg, 5.0f);
  // The pitch not given stays the gaze's.
  PoseOptions gaze_only;
  gaze_only.moment = ShowMoment{4.5};
  EXPECT_EQ(poses[0].look->pitch_deg, seated_poses(models(), gaze_only)[0].look->pitch_deg);
}

TEST(ShowMoment, WithoutAMomentTheAvatarsSitStill) {
  const std::vector<avatar::AvatarPose> poses = seated_poses(models(), {});
  EXPECT_FALSE(poses[0].look.has_value());
  EXPECT_FALSE(poses[0].bone_rotations[size_t(avatar::HumanoidBone::head)].has_value());
  EXPECT_EQ(mouth(poses[0]), 0.0f);
}

TEST(ShowMoment, AMonoRecordingForTwoSeatsIsRefusedNamingIt) {
  speech::AudioClip mono;
  mono.sample_rate_hz = 16000;
  mono.samples.assign(16000, 0.0f);
  const std::string path = ::testing::TempDir() + "/one_mic.wav";
  speech::write_audio_file(path, mono, speech::AudioFormat::Wav16);
  PoseOptions options;
  options.moment = ShowMoment{0.5, path};
  try {
    seated_poses(models(), options);
    FAIL() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("one_mic.wav': 1 channel for 2 avatars"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mesen::app
