// The automatic director on scripted timelines of who holds a turn, ticked at 30 Hz.
#include "mesen/broadcast/director.hpp"

#include <array>
#include <functional>

#include <gtest/gtest.h>

namespace mesen::broadcast {
namespace {

constexpr double kTickS = 1.0 / 30.0;

// Who speaks at time t, seat by seat.
using Timeline = std::function<std::array<bool, 2>(double)>;

std::vector<Cut> direct(const Timeline& speaking, double length_s, DirectorRules rules = {}) {
  Director director(2, rules);
  for (long k = 0; double(k) * kTickS < length_s; ++k) {
    const double t = double(k) * kTickS;
    const std::array<bool, 2> now = speaking(t);
    director.update(t, now);
  }
  return director.cuts();
}

// Seat a and b take turns of turn_s each, a first.
Timeline turns(double turn_s) {
  return [turn_s](double t) {
    const bool a = long(t / turn_s) % 2 == 0;
    return std::array<bool, 2>{a, !a};
  };
}

TEST(Director, StartsOnTheTwoShotAndCutsToTheFirstSpeaker) {
  const std::vector<Cut> cuts = direct(turns(6.0), 5.0);
  ASSERT_GE(cuts.size(), 2u);
  EXPECT_EQ(cuts[0], (Cut{0.0, Shot{ShotKind::twoshot}, "start"}));
  EXPECT_TRUE(cuts[1].shot.of_seat(0)) << shot_name(cuts[1].shot);
  EXPECT_NEAR(cuts[1].time_s, 2.5, kTickS);  // the first shot's minimum length
}

TEST(Director, NoShotIsShorterThanTheMinimumEvenWhenTurnsAreQuick) {
  const std::vector<Cut> cuts = direct(turns(1.2), 60.0);
  ASSERT_GE(cuts.size(), 5u);
  for (size_t i = 1; i < cuts.size(); ++i) EXPECT_GE(cuts[i].time_s - cuts[i - 1].time_s, 2.5 - 1e-9) << i;
}

TEST(Director, ANewTurnIsCutToOnceItHasLastedLongEnough) {
  DirectorRules rules;
  rules.reaction_chance = 0.0;
  const std::vector<Cut> cuts = direct(turns(8.0), 30.0, rules);
  // b's turns start at 8 s and 24 s: each is cut to 0.8 s in, by a's angle's opposite number.
  int checked = 0;
  for (const double start : {8.0, 24.0}) {
    for (const Cut& cut : cuts) {
      if (cut.time_s < start || cut.time_s > start + 1.5) continue;
      EXPECT_TRUE(cut.shot.of_seat(1)) << shot_name(cut.shot) << " at " << cut.time_s;
      EXPECT_NEAR(cut.time_s, start + 0.8, 1.5 * kTickS);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 2);
}

TEST(Director, BackchannelsNeverCut) {
  // a holds a 40 s monologue; b says "mm" (0.5 s) every 3 s, and once "right, yes" (0.69 s).
  DirectorRules rules;
  rules.reaction_chance = 0.0;  // reactions are of b by design: here none should come from b's voice
  const std::vector<Cut> cuts = direct(
      [](double t) {
        const double in_three = t - 3.0 * double(long(t / 3.0));
        const bool b = t > 2.0 && (in_three < 0.5 || (t > 20.0 && t < 20.69));
        return std::array<bool, 2>{true, b};
      },
      40.0, rules);
  for (const Cut& cut : cuts) EXPECT_FALSE(cut.shot.of_seat(1)) << shot_name(cut.shot) << " at " << cut.time_s;
  EXPECT_GE(cuts.size(), 3u);  // the first speaker shot, and other angles every 15 s at most
}

TEST(Director, NoShotOutlastsTheLongest) {
  const std::vector<Cut> cuts = direct([](double) { return std::array<bool, 2>{true, false}; }, 60.0);
  for (size_t i = 1; i < cuts.size(); ++i) EXPECT_LE(cuts[i].time_s - cuts[i - 1].time_s, 15.0 + kTickS) << i;
  EXPECT_LE(60.0 - cuts.back().time_s, 15.0 + kTickS);
}

TEST(Director, TwoSpeakingTogetherGoToTheTwoShot) {
  // a speaks from 0; b joins at 10 s and both go on: 2 s of overlap later, the two-shot.
  const std::vector<Cut> cuts = direct([](double t) { return std::array<bool, 2>{true, t >= 10.0}; }, 16.0);
  bool found = false;
  for (const Cut& cut : cuts) {
    if (cut.time_s < 10.0) continue;
    EXPECT_EQ(cut.shot, Shot{ShotKind::twoshot});
    EXPECT_EQ(cut.reason, "both speak");
    EXPECT_LE(cut.time_s, 12.0 + 2.5 + kTickS);  // the overlap's 2 s, and at most a minimum shot's wait
    found = true;
    break;
  }
  EXPECT_TRUE(found);
}

TEST(Director, NobodySpeakingGoesToTheGroup) {
  const std::vector<Cut> cuts = direct([](double t) { return std::array<bool, 2>{t < 8.0, false}; }, 14.0);
  ASSERT_FALSE(cuts.empty());
  EXPECT_TRUE(cuts.back().shot.is_group()) << shot_name(cuts.back().shot);
  EXPECT_EQ(cuts.back().reason, "nobody speaks");
  EXPECT_NEAR(cuts.back().time_s, 10.0, kTickS);
}

TEST(Director, AListenersReactionComesNowAndThenAndGoesBackToTheSpeaker) {
  // Long turns: some speaker shots give way to the listener's close-up, then back.
  const std::vector<Cut> cuts = direct(turns(20.0), 240.0);
  int reactions = 0;
  for (size_t i = 0; i < cuts.size(); ++i) {
    if (cuts[i].reason != "reaction") continue;
    ++reactions;
    EXPECT_EQ(cuts[i].shot.kind, ShotKind::closeup);
    ASSERT_LT(i + 1, cuts.size());
    EXPECT_EQ(cuts[i + 1].reason, "back to the speaker");
    EXPECT_NE(cuts[i + 1].shot.seat, cuts[i].shot.seat);
  }
  EXPECT_GE(reactions, 2);
  EXPECT_LE(reactions, 20);
}

TEST(Director, ALongExchangeOpensWideNowAndThen) {
  DirectorRules rules;
  rules.reaction_chance = 0.0;
  const std::vector<Cut> cuts = direct(turns(5.0), 120.0, rules);
  int wides = 0;
  for (const Cut& cut : cuts) wides += cut.reason == "a long exchange" ? 1 : 0;
  EXPECT_GE(wides, 2);
  EXPECT_LE(wides, 4);
}

TEST(Director, TheSameTimelineGivesTheSameCutsAndTheSeedChangesTheReactions) {
  const Timeline long_turns = turns(20.0);
  EXPECT_EQ(direct(long_turns, 200.0), direct(long_turns, 200.0));
  DirectorRules other;
  other.seed = 99;
  bool differs = false;
  for (uint64_t seed = 2; seed < 8 && !differs; ++seed) {
    other.seed = seed;
    differs = direct(long_turns, 200.0, other) != direct(long_turns, 200.0);
  }
  EXPECT_TRUE(differs);
}

TEST(Director, TheOperatorsCutPausesTheDirectorUntilHandedBack) {
  Director director(2, DirectorRules{});
  const std::array<bool, 2> a_speaks{true, false};
  double t = 0.0;
  for (; t < 1.0; t += kTickS) director.update(t, a_speaks);
  director.take(t, Shot{ShotKind::closeup, 1});
  EXPECT_FALSE(director.automatic());
  for (; t < 30.0; t += kTickS) director.update(t, a_speaks);
  EXPECT_EQ(director.program(), (Shot{ShotKind::closeup, 1}));  // held though a speaks, past the longest shot
  ASSERT_TRUE(director.next(t));
  EXPECT_TRUE(director.next(t)->shot.of_seat(0));  // what it would take: a's shot
  director.resume();
  director.update(t, a_speaks);
  EXPECT_TRUE(director.program().of_seat(0));
  EXPECT_EQ(director.cuts().back().reason, "a new turn");
}

TEST(Director, TurnedOffItHoldsTheProgramUntilTurnedOn) {
  Director director(2, DirectorRules{});
  double t = 0.0;
  for (; t < 1.0; t += kTickS) director.update(t, std::array<bool, 2>{false, false});
  director.pause();
  for (; t < 30.0; t += kTickS) director.update(t, std::array<bool, 2>{true, false});
  EXPECT_EQ(director.program(), Shot{ShotKind::twoshot});  // a spoke for 29 s: no cut
  EXPECT_EQ(director.cuts().size(), 1u);
  director.resume();
  director.update(t, std::array<bool, 2>{true, false});
  EXPECT_TRUE(director.program().of_seat(0));
}

TEST(Director, RulesThatContradictEachOtherAreRefusedByName) {
  DirectorRules rules;
  rules.turn_before_cut_s = 0.5;  // shorter than a backchannel
  EXPECT_THROW(Director(2, rules), std::invalid_argument);
  rules = {};
  rules.max_shot_s = 2.0;
  try {
    Director director(2, rules);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "director: max_shot_s must be longer than min_shot_s");
  }
  EXPECT_THROW(Director(1, DirectorRules{}), std::invalid_argument);
}

TEST(Director, ThreeSeatsGoWideWhenTwoSpeakTogether) {
  Director director(3, DirectorRules{});
  double t = 0.0;
  for (; t < 10.0; t += kTickS) director.update(t, std::array<bool, 3>{false, true, false});
  EXPECT_TRUE(director.program().of_seat(1));
  for (; t < 16.0; t += kTickS) director.update(t, std::array<bool, 3>{false, true, true});
  EXPECT_EQ(director.program(), Shot{ShotKind::wide});
}

}  // namespace
}  // namespace mesen::broadcast
