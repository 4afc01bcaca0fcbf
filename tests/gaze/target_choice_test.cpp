// Pins who "the partner" is (GAZE_MODEL.md §3: two seats reduce to the paper) and which point of
// the partner, or off it, an episode looks at (§2).
#include <array>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "mesen/gaze/preset.hpp"
#include "mesen/random/rng.hpp"
#include "mesen/gaze/target_choice.hpp"

namespace mesen::gaze {
namespace {

using S = SpeechState;
constexpr std::array<S, kSpeechStateCount> kAllStates = {
    S::SpeechStart, S::SpeakingShort, S::SpeakingLong, S::Listening, S::Idle, S::Yielding};

std::vector<SeatPoints> seats_in(std::initializer_list<S> states) {
  std::vector<SeatPoints> seats;
  for (S s : states) {
    SeatPoints p;
    p.state = s;
    seats.push_back(p);
  }
  return seats;
}

// How often each seat is chosen over `draws` picks (index n counts −1).
std::vector<int> tally(const std::vector<SeatPoints>& seats, int self, const std::vector<double>& last,
                       double now_s, int draws, std::uint64_t seed = 11) {
  random::Rng rng(seed);
  std::vector<int> count(seats.size() + 1, 0);
  for (int i = 0; i < draws; ++i) {
    const int k = choose_partner(seats, self, seats[static_cast<std::size_t>(self)].state, last,
                                 now_s, rng);
    count[k < 0 ? seats.size() : static_cast<std::size_t>(k)] += 1;
  }
  return count;
}

const std::vector<double> kNeverLooked(8, -1e9);

TEST(TargetChoice, WithTwoSeatsThePartnerIsAlwaysTheOtherSeat) {
  for (S self_state : kAllStates)
    for (S other_state : kAllStates)
      for (int self : {0, 1}) {
        std::vector<SeatPoints> seats = seats_in({other_state, other_state});
        seats[static_cast<std::size_t>(self)].state = self_state;
        const std::vector<int> n = tally(seats, self, kNeverLooked, 0.0, 500);
        EXPECT_EQ(n[static_cast<std::size_t>(1 - self)], 500)
            << speech_state_name(self_state) << " / " << speech_state_name(other_state);
      }
}

TEST(TargetChoice, AListenersPartnerIsTheSeatThatSpeaks) {
  for (S speaking : {S::SpeechStart, S::SpeakingShort, S::SpeakingLong}) {
    const std::vector<int> n = tally(seats_in({S::Listening, S::Listening, speaking}), 0,
                                     kNeverLooked, 0.0, 2000);
    EXPECT_EQ(n[2], 2000) << speech_state_name(speaking);
  }
  // A seat that yields (natural preset) still holds the floor.
  const std::vector<int> y = tally(seats_in({S::Listening, S::Yielding, S::Listening}), 0,
                                   kNeverLooked, 0.0, 2000);
  EXPECT_EQ(y[1], 2000);
}

TEST(TargetChoice, ASpeakerPicksOnlyListeners) {
  // Both 0 and 1 speak at once; only seat 2 listens.
  const std::vector<int> n = tally(seats_in({S::SpeakingLong, S::SpeechStart, S::Listening}), 0,
                                   kNeverLooked, 0.0, 2000);
  EXPECT_EQ(n[2], 2000);
}

TEST(TargetChoice, ASpeakerFavoursTheListenerLookedAtLeastRecently) {
  const std::vector<SeatPoints> seats = seats_in({S::SpeakingLong, S::Listening, S::Listening});
  const double now_s = 100.0;
  const int draws = 100000;
  for (int least_recent : {1, 2}) {
    std::vector<double> last = {0.0, now_s - 0.2, now_s - 0.2};
    last[static_cast<std::size_t>(least_recent)] = now_s - 6.0;
    const std::vector<int> n = tally(seats, 0, last, now_s, draws);
    const double share = static_cast<double>(n[static_cast<std::size_t>(least_recent)]) / draws;
    EXPECT_GT(share, 0.5);  // GAZE_MODEL.md §3
    // target_choice.hpp's weights: 0.5 s + time since the last look (at most 10 s).
    EXPECT_NEAR(share, 6.5 / (6.5 + 0.7), 0.01);
    EXPECT_EQ(n[0], 0);
  }
}

TEST(TargetChoice, ASpeakerPicksEitherListenerWhenNeitherWasLookedAtRecently) {
  const std::vector<int> n = tally(seats_in({S::SpeechStart, S::Listening, S::Listening}), 0,
                                   kNeverLooked, 50.0, 100000);
  EXPECT_NEAR(n[1] / 100000.0, 0.5, 0.01);
  EXPECT_NEAR(n[2] / 100000.0, 0.5, 0.01);
}

TEST(TargetChoice, IdlePicksAnyOtherPresentSeat) {
  std::vector<SeatPoints> seats = seats_in({S::Idle, S::Idle, S::Idle, S::Idle});
  seats[2].present = false;
  // Recency does not matter when idle.
  const std::vector<double> last = {0.0, 99.9, 0.0, 0.0};
  const std::vector<int> n = tally(seats, 0, last, 100.0, 90000);
  EXPECT_EQ(n[0], 0);
  EXPECT_EQ(n[2], 0);
  EXPECT_NEAR(n[1] / 90000.0, 0.5, 0.01);
  EXPECT_NEAR(n[3] / 90000.0, 0.5, 0.01);
}

TEST(TargetChoice, AbsentSeatsAreNeverChosen) {
  for (S self_state : kAllStates)
    for (S other_state : kAllStates) {
      std::vector<SeatPoints> seats = seats_in({self_state, other_state, other_state, S::Listening});
      seats[1].present = false;
      seats[3].present = false;
      const std::vector<int> n = tally(seats, 0, kNeverLooked, 0.0, 300);
      EXPECT_EQ(n[1], 0);
      EXPECT_EQ(n[3], 0);
      EXPECT_EQ(n[2], 300);  // the only one there, whatever its role
    }
}

TEST(TargetChoice, ALoneSeatHasNoPartner) {
  random::Rng rng(1);
  for (S s : kAllStates) {
    EXPECT_EQ(choose_partner(seats_in({s}), 0, s, kNeverLooked, 0.0, rng), -1);
    std::vector<SeatPoints> empty_room = seats_in({s, S::Listening, S::SpeakingLong});
    empty_room[1].present = false;
    empty_room[2].present = false;
    EXPECT_EQ(choose_partner(empty_room, 0, s, kNeverLooked, 0.0, rng), -1);
  }
}

TEST(TargetChoice, EligibilityFollowsTheRoles) {
  const std::vector<SeatPoints> seats = seats_in({S::Listening, S::SpeakingShort, S::Listening});
  EXPECT_TRUE(is_eligible_partner(seats, 0, S::Listening, 1));
  EXPECT_FALSE(is_eligible_partner(seats, 0, S::Listening, 2));  // another listener
  EXPECT_FALSE(is_eligible_partner(seats, 0, S::Listening, 0));  // never oneself
  EXPECT_FALSE(is_eligible_partner(seats, 0, S::Listening, -1));
  EXPECT_FALSE(is_eligible_partner(seats, 0, S::Listening, 3));
  EXPECT_TRUE(is_eligible_partner(seats, 1, S::SpeakingShort, 0));
  EXPECT_TRUE(is_eligible_partner(seats, 1, S::SpeakingShort, 2));
}

TEST(TargetChoice, FallsBackToAnyPresentSeatWhenNobodyFitsTheRole) {
  // A listener with nobody speaking (states lag a frame): some partner still exists.
  const std::vector<int> n = tally(seats_in({S::Listening, S::Idle, S::Idle}), 0, kNeverLooked,
                                   0.0, 1000);
  EXPECT_EQ(n[0], 0);
  EXPECT_EQ(n[3], 0);
  EXPECT_EQ(n[1] + n[2], 1000);
}

TEST(TargetChoice, ALookGoesToTheFaceAtTheFaceProbability) {
  const GazePreset preset = preset_paper();
  ASSERT_DOUBLE_EQ(preset.face_probability, 0.7);  // GAZE_MODEL.md §2
  random::Rng rng(21);
  const int n = 200000;
  int face = 0;
  for (int i = 0; i < n; ++i) {
    const GazeTarget t = choose_look(3, preset, rng);
    ASSERT_EQ(t.seat, 3);
    ASSERT_TRUE(t.at_partner());
    face += t.kind == TargetKind::Face ? 1 : 0;
  }
  EXPECT_NEAR(static_cast<double>(face) / n, 0.7, 0.005);
}

TEST(TargetChoice, AvertedOffsetsAreTenToTwentyFiveDegrees) {
  const GazePreset preset = preset_paper();
  random::Rng rng(22);
  double least = 1e9, most = 0.0;
  for (int i = 0; i < 100000; ++i) {
    const GazeTarget t = choose_averted(1, preset, Personality{}, false, rng);
    ASSERT_EQ(t.kind, TargetKind::Averted);
    ASSERT_EQ(t.seat, 1);
    ASSERT_FALSE(t.at_partner());
    const double m = std::hypot(t.avert_yaw_deg, t.avert_pitch_deg);
    least = std::min(least, m);
    most = std::max(most, m);
  }
  EXPECT_GE(least, 10.0 - 1e-9);
  EXPECT_LE(most, 25.0 + 1e-9);
  EXPECT_LT(least, 10.1);  // the whole range is used
  EXPECT_GT(most, 24.9);
}

TEST(TargetChoice, AvertedPointsGoBelowOrToTheSideMoreOftenThanAbove) {
  const GazePreset preset = preset_paper();
  random::Rng rng(23);
  const int n = 200000;
  int below = 0, above = 0, side = 0, lower_half = 0, upper_half = 0;
  for (int i = 0; i < n; ++i) {
    const GazeTarget t = choose_averted(1, preset, Personality{}, false, rng);
    const double m = std::hypot(t.avert_yaw_deg, t.avert_pitch_deg);
    if (t.avert_pitch_deg < -0.7 * m) ++below;        // within 45° of straight down
    else if (t.avert_pitch_deg > 0.7 * m) ++above;    // within 45° of straight up
    else ++side;
    if (t.avert_pitch_deg < 0.0) ++lower_half;
    if (t.avert_pitch_deg > 0.0) ++upper_half;
  }
  EXPECT_GT(below, above);
  EXPECT_GT(side, above);
  EXPECT_GT(lower_half, upper_half);
  // preset.hpp's AvertLaw weights: below 0.4, side 0.4, above 0.2.
  EXPECT_NEAR(static_cast<double>(below) / n, 0.4, 0.01);
  EXPECT_NEAR(static_cast<double>(above) / n, 0.2, 0.01);
}

TEST(TargetChoice, CameraTargetsOnlyForHostsWithCameraAwarenessAndACamera) {
  for (bool awareness : {false, true})
    for (bool host : {false, true})
      for (bool camera : {false, true}) {
        GazePreset preset = preset_paper();
        preset.camera_awareness = awareness;
        Personality who;
        who.is_host = host;
        random::Rng rng(24);
        int cameras = 0;
        const int n = 20000;
        for (int i = 0; i < n; ++i)
          cameras += choose_averted(1, preset, who, camera, rng).kind == TargetKind::Camera ? 1 : 0;
        if (awareness && host && camera) {
          EXPECT_NEAR(static_cast<double>(cameras) / n, preset.camera_look_probability, 0.01);
        } else {
          EXPECT_EQ(cameras, 0) << awareness << host << camera;
        }
      }
}

}  // namespace
}  // namespace mesen::gaze
