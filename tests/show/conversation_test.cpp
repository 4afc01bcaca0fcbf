// The show's conversation pipeline on the bundled set, avatars and two-mic conversation:
// gaze_seats from the avatars' bones, then ConversationDriver over the whole two minutes.
// Speaking follows the labels, the listener looks at the speaker most of the time, the same
// seed gives the same gaze, and another seed another.
#include "mesen/show/conversation_driver.hpp"

#include <gtest/gtest.h>

#include <string>

#include "mesen/avatar/load.hpp"
#include "mesen/show/seating.hpp"
#include "mesen/show/studio_set.hpp"
#include "mesen/speech/audio_file.hpp"
#include "mesen/speech/rttm.hpp"

namespace mesen::show {
namespace {

const std::string assets = MESEN_ASSETS_DIR;

struct Cast {
  std::vector<avatar::AvatarModel> avatars;
  std::vector<avatar::AvatarPose> seated;
};

const Cast& cast() {
  static const Cast c = [] {
    Cast made;
    const StudioSet set = load_studio_set(assets + "/set/studio.glb");
    for (const char* name : {"host", "guest"}) made.avatars.push_back(avatar::load_avatar(assets + "/avatars/" + name + ".vrm"));
    for (size_t k = 0; k < 2; ++k) {
      avatar::AvatarPose pose;
      pose.world_from_model = world_from_model_at_seat(made.avatars[k], set.world_from_seat_hips[k]);
      add_seated_pose(pose);
      made.seated.push_back(pose);
    }
    return made;
  }();
  return c;
}

TEST(GazeSeats, EyesAtTheEyeBonesAndThePartnerInFront) {
  const std::vector<GazeSeat> seats = gaze_seats(cast().avatars, cast().seated);
  ASSERT_EQ(seats.size(), 2u);
  const std::vector<gaze::SeatPoints> points = seat_points(seats);
  for (int k = 0; k < 2; ++k) {
    const GazeSeat& s = seats[size_t(k)];
    EXPECT_GT(s.torso_eyes_m.y, 0.25) << "the eyes well above the chest";
    EXPECT_LT(s.torso_eyes_m.y, 0.7);
    // The partner's face, in this torso's frame: ahead (+Z), at about the same height.
    const glm::dvec3 partner = glm::inverse(s.world_from_torso.orientation) *
                               (points[size_t(1 - k)].face_world_m - s.world_from_torso.position_m);
    EXPECT_GT(partner.z, 1.0) << "seat " << k;
    EXPECT_LT(std::abs(partner.x), 0.9 * partner.z) << "within about 40° of straight ahead";
  }
}

class WholeConversation : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    clip = new speech::AudioClip(speech::read_audio_file(assets + "/conversation/two_mics.flac"));
    mics = new std::vector<speech::AudioClip>{speech::channel_of(*clip, 0), speech::channel_of(*clip, 1)};
  }
  static void TearDownTestSuite() {
    delete clip;
    delete mics;
  }
  // Plays the conversation up to until_s, calling each(driver) after every hop.
  template <typename Each>
  static void play(std::uint64_t seed, double until_s, Each each) {
    ConversationSetup setup;
    setup.seats = gaze_seats(cast().avatars, cast().seated);
    setup.sample_rate_hz = clip->sample_rate_hz;
    setup.seed = seed;
    ConversationDriver driver(setup);
    const size_t hop = size_t(driver.hop_samples());
    for (size_t at = 0; at + hop <= (*mics)[0].samples.size() && driver.now_s() < until_s; at += hop) {
      const std::span<const float> hops[2] = {std::span<const float>((*mics)[0].samples).subspan(at, hop),
                                              std::span<const float>((*mics)[1].samples).subspan(at, hop)};
      driver.push(hops);
      each(driver);
    }
  }
  static speech::AudioClip* clip;
  static std::vector<speech::AudioClip>* mics;
};
speech::AudioClip* WholeConversation::clip = nullptr;
std::vector<speech::AudioClip>* WholeConversation::mics = nullptr;

TEST_F(WholeConversation, SpeakingFollowsTheLabelsAndListenersLookAtTheSpeaker) {
  const speech::VoiceActivity labels = speech::read_rttm(assets + "/conversation/two_mics.rttm");
  speech::ActivityCursor truth(labels);
  long frames = 0, agree = 0, listening = 0, listener_at_speaker = 0, mouth_open_silent = 0, silent = 0;
  play(1, 1e9, [&](const ConversationDriver& d) {
    const double t = d.now_s() - d.hop_s();
    for (int k = 0; k < 2; ++k) {
      ++frames;
      const bool said = truth.speaking(k, t);
      agree += d.voice()[size_t(k)].speaking == said;
      if (d.state(k) == gaze::SpeechState::Listening) {
        ++listening;
        listener_at_speaker += d.gaze()[size_t(k)].target.at_partner();
      }
      if (!said) {
        ++silent;
        float mouth = 0.0f;
        for (const float v : d.voice()[size_t(k)].visemes) mouth += v;
        mouth_open_silent += mouth > 0.3f;
      }
    }
  });
  RecordProperty("speech_agreement_permille", int(1000 * agree / frames));
  RecordProperty("listener_at_speaker_permille", int(1000 * listener_at_speaker / std::max(listening, 1L)));
  RecordProperty("mouth_open_silent_permille", int(1000 * mouth_open_silent / std::max(silent, 1L)));
  EXPECT_GT(frames, 2 * 11900) << "the whole 120 s";
  EXPECT_GT(double(agree) / double(frames), 0.85) << "detected speech against the labels, per 10 ms";
  ASSERT_GT(listening, 1000);
  // GAZE_MODEL.md §5: a listener looks at the speaker about 75% of the time (natural preset).
  EXPECT_GT(double(listener_at_speaker) / double(listening), 0.6);
  EXPECT_LT(double(mouth_open_silent) / double(silent), 0.05) << "mouths stay shut while silent";
}

TEST_F(WholeConversation, TheSameSeedGivesTheSameGazeAndAnotherAnother) {
  const auto gaze_at_20s = [](std::uint64_t seed) {
    std::vector<gaze::GazeOutput> out;
    play(seed, 20.0, [&](const ConversationDriver& d) { out.assign(d.gaze().begin(), d.gaze().end()); });
    return out;
  };
  const std::vector<gaze::GazeOutput> a = gaze_at_20s(7), b = gaze_at_20s(7);
  ASSERT_EQ(a.size(), 2u);
  for (size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(a[k].head_yaw_deg, b[k].head_yaw_deg);
    EXPECT_EQ(a[k].left_eye.pitch_deg, b[k].left_eye.pitch_deg);
    EXPECT_EQ(a[k].target, b[k].target);
  }
  // Another seed: some seat's head is elsewhere at 20 s.
  const std::vector<gaze::GazeOutput> c = gaze_at_20s(8);
  EXPECT_TRUE(std::abs(c[0].head_yaw_deg - a[0].head_yaw_deg) + std::abs(c[1].head_yaw_deg - a[1].head_yaw_deg) > 0.1 ||
              !(c[0].target == a[0].target) || !(c[1].target == a[1].target));
}

// Each seat's own gaze preset, and one changed live.
TEST(ConversationDriver, EachSeatHasItsOwnPresetAndTheOperatorMayChangeIt) {
  ConversationSetup setup;
  setup.seats.resize(2);
  setup.preset = gaze::preset_natural();
  setup.presets = {gaze::preset_paper()};  // seat 1: the show's
  ConversationDriver driver(setup);
  EXPECT_EQ(driver.preset(0).name, "paper");
  EXPECT_EQ(driver.preset(1).name, "natural");
  driver.set_preset(1, gaze::preset_paper());
  EXPECT_EQ(driver.preset(1).name, "paper");
}

TEST(ConversationDriver, NoSeatsOrATooLowRateIsRefused) {
  EXPECT_THROW(ConversationDriver(ConversationSetup{}), std::invalid_argument);
  ConversationSetup low;
  low.seats.resize(2);
  low.sample_rate_hz = 4000;
  EXPECT_THROW(ConversationDriver{low}, std::invalid_argument);
}

}  // namespace
}  // namespace mesen::show
