// Pins the speech states of GAZE_MODEL.md §2 (and §4's yielding) as the tracker derives them
// from voice activity, at 100 Hz.
#include <functional>
#include <vector>

#include <gtest/gtest.h>

#include "mesen/gaze/speech_states.hpp"

namespace mesen::gaze {
namespace {

using S = SpeechState;
constexpr int kHz = 100;

// Voice activity of every seat at frame k (t = k / 100 s); the states after each frame.
using Activity = std::function<std::vector<bool>(int frame)>;

struct Timeline {
  std::vector<std::vector<S>> states;  // [frame][seat]
};

Timeline track(int seats, SpeechStateRules rules, double seconds, const Activity& activity) {
  SpeechStateTracker tracker(seats, rules);
  Timeline r;
  const int frames = static_cast<int>(seconds * kHz);
  for (int k = 0; k <= frames; ++k) {
    const std::vector<bool> v = activity(k);
    const bool buf[8] = {v.size() > 0 && v[0], v.size() > 1 && v[1], v.size() > 2 && v[2]};
    tracker.update(static_cast<double>(k) / kHz, std::span<const bool>(buf, static_cast<std::size_t>(seats)));
    r.states.emplace_back(tracker.states().begin(), tracker.states().end());
  }
  return r;
}

// Speaking during [from_s, to_s): frames from round(from·100) to round(to·100) − 1.
bool during(int frame, double from_s, double to_s) {
  return frame >= static_cast<int>(from_s * kHz + 0.5) && frame < static_cast<int>(to_s * kHz + 0.5);
}

SpeechStateRules yielding_rules() {
  SpeechStateRules rules;
  rules.turn_yielding = true;
  return rules;
}

// Every frame with t in [from_s, to_s] has `state` for `seat`.
void expect_state(const Timeline& r, int seat, double from_s, double to_s, S state) {
  for (int k = static_cast<int>(from_s * kHz + 0.5); k <= static_cast<int>(to_s * kHz + 0.5); ++k)
    ASSERT_EQ(r.states[static_cast<std::size_t>(k)][static_cast<std::size_t>(seat)], state)
        << "seat " << seat << " at t = " << static_cast<double>(k) / kHz << " s, expected "
        << speech_state_name(state) << ", got "
        << speech_state_name(r.states[static_cast<std::size_t>(k)][static_cast<std::size_t>(seat)]);
}

TEST(SpeechStates, NobodySpeakingIsIdle) {
  const Timeline r = track(2, {}, 5.0, [](int) { return std::vector<bool>{false, false}; });
  expect_state(r, 0, 0.0, 5.0, S::Idle);
  expect_state(r, 1, 0.0, 5.0, S::Idle);
}

TEST(SpeechStates, SpeechStartThenUnderFiveSecondsThenFiveOrLonger) {
  // Seat 0 speaks from 2.0 s to 10.0 s.
  const Timeline r = track(2, {}, 12.0, [](int k) { return std::vector<bool>{during(k, 2.0, 10.0), false}; });
  expect_state(r, 0, 0.0, 1.99, S::Idle);
  expect_state(r, 0, 2.00, 2.99, S::SpeechStart);   // the first 1.0 s after onset
  expect_state(r, 0, 3.01, 6.99, S::SpeakingShort);  // under 5 s since onset
  expect_state(r, 0, 7.01, 9.99, S::SpeakingLong);   // 5 s or more
  expect_state(r, 0, 10.00, 12.0, S::Idle);          // no yielding in the paper
}

TEST(SpeechStates, TheSilentPartnerIsListening) {
  const Timeline r = track(2, {}, 12.0, [](int k) { return std::vector<bool>{during(k, 2.0, 10.0), false}; });
  expect_state(r, 1, 0.0, 1.99, S::Idle);
  expect_state(r, 1, 2.00, 9.99, S::Listening);
  expect_state(r, 1, 10.00, 12.0, S::Idle);
}

TEST(SpeechStates, BothSpeakingIsSpeakingForEach) {
  // Seat 0 from 1.0 s, seat 1 from 2.5 s, both until 9.0 s.
  const Timeline r = track(2, {}, 10.0, [](int k) {
    return std::vector<bool>{during(k, 1.0, 9.0), during(k, 2.5, 9.0)};
  });
  expect_state(r, 1, 1.00, 2.49, S::Listening);
  expect_state(r, 1, 2.50, 3.49, S::SpeechStart);
  expect_state(r, 0, 2.50, 5.99, S::SpeakingShort);
  expect_state(r, 1, 3.51, 7.49, S::SpeakingShort);
  expect_state(r, 0, 6.01, 8.99, S::SpeakingLong);
  expect_state(r, 1, 7.51, 8.99, S::SpeakingLong);
  expect_state(r, 0, 9.00, 10.0, S::Idle);
  expect_state(r, 1, 9.00, 10.0, S::Idle);
}

TEST(SpeechStates, ANewOnsetRestartsSpeechStart) {
  // Two utterances: 1–3 s and 4–5 s. The second begins with speech start again.
  const Timeline r = track(2, {}, 6.0, [](int k) {
    return std::vector<bool>{during(k, 1.0, 3.0) || during(k, 4.0, 5.0), false};
  });
  expect_state(r, 0, 2.01, 2.99, S::SpeakingShort);
  expect_state(r, 0, 3.00, 3.99, S::Idle);
  expect_state(r, 0, 4.00, 4.99, S::SpeechStart);
}

TEST(SpeechStates, WithThreeSeatsEverySilentSeatListens) {
  const Timeline r = track(3, {}, 4.0, [](int k) {
    return std::vector<bool>{false, during(k, 1.0, 3.0), false};
  });
  expect_state(r, 1, 1.00, 1.99, S::SpeechStart);
  expect_state(r, 0, 1.00, 2.99, S::Listening);
  expect_state(r, 2, 1.00, 2.99, S::Listening);
  expect_state(r, 0, 3.00, 4.0, S::Idle);
}

TEST(SpeechStates, YieldingForOneSecondAfterAnUtterance) {
  // Seat 0 speaks 1.0–4.0 s (3 s ≥ yielding_min_utterance_s); seat 1 silent.
  const Timeline r = track(2, yielding_rules(), 7.0, [](int k) {
    return std::vector<bool>{during(k, 1.0, 4.0), false};
  });
  expect_state(r, 0, 2.01, 3.99, S::SpeakingShort);
  expect_state(r, 0, 4.01, 4.99, S::Yielding);
  expect_state(r, 0, 5.01, 7.0, S::Idle);
  expect_state(r, 1, 1.00, 3.99, S::Listening);
  expect_state(r, 1, 4.01, 4.99, S::Listening);  // the listener keeps looking at the yielder
  expect_state(r, 1, 5.01, 7.0, S::Idle);
}

// Each seat's own rules (a seat's own gaze preset): both speak 1–4 s; seat 0 yields after its
// turn, seat 1 does not (and listens to the yielding seat 0).
TEST(SpeechStates, EachSeatYieldsByItsOwnRules) {
  SpeechStateTracker tracker(2, SpeechStateRules{});
  tracker.set_rules(0, yielding_rules());
  std::vector<S> at_4_5_s;
  for (int k = 0; k <= 600; ++k) {
    const bool both[2] = {during(k, 1.0, 4.0), during(k, 1.0, 4.0)};
    tracker.update(double(k) / kHz, std::span<const bool>(both, 2));
    if (k == 450) at_4_5_s.assign(tracker.states().begin(), tracker.states().end());
  }
  ASSERT_EQ(at_4_5_s.size(), 2u);
  EXPECT_EQ(at_4_5_s[0], S::Yielding);
  EXPECT_EQ(at_4_5_s[1], S::Listening);  // it does not yield: it listens to the one who does
}

TEST(SpeechStates, YieldingAfterALongUtteranceToo) {
  const Timeline r = track(2, yielding_rules(), 10.0, [](int k) {
    return std::vector<bool>{during(k, 1.0, 7.5), false};
  });
  expect_state(r, 0, 6.01, 7.49, S::SpeakingLong);
  expect_state(r, 0, 7.51, 8.49, S::Yielding);
  expect_state(r, 1, 7.51, 8.49, S::Listening);
  expect_state(r, 0, 8.51, 10.0, S::Idle);
}

TEST(SpeechStates, AShortBackchannelDoesNotYield) {
  // 0.5 s < yielding_min_utterance_s (1.0 s).
  const Timeline r = track(2, yielding_rules(), 4.0, [](int k) {
    return std::vector<bool>{during(k, 1.0, 1.5), false};
  });
  expect_state(r, 0, 1.00, 1.49, S::SpeechStart);
  expect_state(r, 0, 1.51, 4.0, S::Idle);
  expect_state(r, 1, 1.51, 4.0, S::Idle);
}

TEST(SpeechStates, SpeakingAgainCancelsYielding) {
  // An utterance 1–3 s (yields until 4 s), then a short one 3.3–3.5 s: once that short one ends
  // the seat is idle, not back in the first utterance's yielding.
  const Timeline r = track(2, yielding_rules(), 5.0, [](int k) {
    return std::vector<bool>{during(k, 1.0, 3.0) || during(k, 3.3, 3.5), false};
  });
  expect_state(r, 0, 3.01, 3.29, S::Yielding);
  expect_state(r, 0, 3.30, 3.49, S::SpeechStart);
  expect_state(r, 0, 3.51, 5.0, S::Idle);
  expect_state(r, 1, 3.51, 5.0, S::Idle);
}

TEST(SpeechStates, TheOtherSeatSpeakingDuringYieldingSpeaks) {
  // Seat 1 takes the turn 0.5 s into seat 0's yielding: seat 1 speaks (speech start).
  const Timeline r = track(2, yielding_rules(), 6.0, [](int k) {
    return std::vector<bool>{during(k, 1.0, 3.0), during(k, 3.5, 6.0)};
  });
  expect_state(r, 1, 3.01, 3.49, S::Listening);
  expect_state(r, 1, 3.50, 4.49, S::SpeechStart);
  expect_state(r, 0, 4.01, 6.0, S::Listening);
}

TEST(SpeechStates, NoYieldingWhenTurnYieldingIsOff) {
  const Timeline r = track(2, {}, 6.0, [](int k) { return std::vector<bool>{during(k, 1.0, 4.0), false}; });
  for (const auto& frame : r.states)
    for (S s : frame) ASSERT_NE(s, S::Yielding);
}

}  // namespace
}  // namespace mesen::gaze
