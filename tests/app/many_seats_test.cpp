// Three seats behave as GAZE_MODEL.md §3 says: listeners look at the speaker, the speaker
// spreads its looks over the listeners, favouring the one looked at least recently.
#include <gtest/gtest.h>

#include <array>

#include "gazesim/simulation.hpp"
#include "mesen/speech/conversation_generator.hpp"

using namespace mesen::app;
using mesen::gaze::SpeechState;

TEST(ManySeats, ThreeSeatsFollowSectionThree) {
  mesen::speech::ConversationShape shape;
  shape.seats = 3;
  shape.length_s = 30.0 * 60.0;
  shape.seed = 3;
  const auto activity = mesen::speech::generate_conversation(shape);
  SimulationSetup setup;
  setup.preset = mesen::gaze::preset_paper();
  setup.layout = circle_layout(3);
  setup.seed = 3;

  long listener_looks = 0, listener_looks_at_floor = 0;
  // Per speaking seat: frames at each listener, and consecutive looks at the same listener.
  std::array<std::array<long, 3>, 3> speaker_frames{};
  std::array<int, 3> last_looked{-1, -1, -1};
  long new_looks = 0, switched = 0;
  std::array<bool, 3> was_looking{};
  // The sink sees seats 0, 1, 2 of each frame in turn: judge the frame at seat 2.
  std::vector<FrameRecord> frame(3);
  const FrameSink check = [&](const FrameRecord& f) {
    frame[f.seat] = f;
    if (f.seat != 2) return;
    for (int k = 0; k < 3; ++k) {
      const auto& g = frame[k].gaze;
      const bool looking = g.target.at_partner();
      if (frame[k].state == SpeechState::Listening && looking) {
        ++listener_looks;
        const SpeechState other = frame[g.target.seat].state;
        if (mesen::gaze::is_speaking(other) || other == SpeechState::Yielding) ++listener_looks_at_floor;
      }
      const bool speaking_alone = mesen::gaze::is_speaking(frame[k].state) &&
                                  frame[(k + 1) % 3].state == SpeechState::Listening &&
                                  frame[(k + 2) % 3].state == SpeechState::Listening;
      if (speaking_alone && looking) {
        ++speaker_frames[k][g.target.seat];
        if (!was_looking[k]) {
          if (last_looked[k] >= 0) {
            ++new_looks;
            if (g.target.seat != last_looked[k]) ++switched;
          }
          last_looked[k] = g.target.seat;
        }
      }
      was_looking[k] = looking;
    }
  };
  simulate_timeline(setup, activity, check);

  ASSERT_GT(listener_looks, 10000);
  EXPECT_EQ(listener_looks_at_floor, listener_looks);  // listeners only ever look at who holds the floor
  for (int k = 0; k < 3; ++k) {
    long total = 0;
    for (int j = 0; j < 3; ++j) total += speaker_frames[k][j];
    ASSERT_GT(total, 1000) << "seat " << k;
    EXPECT_EQ(speaker_frames[k][k], 0);
    for (int j = 0; j < 3; ++j) {
      if (j != k) {
        EXPECT_GT(static_cast<double>(speaker_frames[k][j]) / static_cast<double>(total), 0.3) << k << " → " << j;
      }
    }
  }
  // Favouring the least recently looked-at listener: the next look goes to the other
  // listener more often than a fair coin would send it.
  ASSERT_GT(new_looks, 300);
  EXPECT_GT(static_cast<double>(switched) / static_cast<double>(new_looks), 0.55);
}
