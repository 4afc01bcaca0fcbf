// A turn goes on through its short pauses (issue 13): the live detector ends an utterance a
// hangover (250 ms) after the voice, so a speaker who stops for breath or a word for half a
// second starts a new "speech start" and their gaze with it. Before speech states drive gaze, a
// seat's turn is held through a pause while its voice has been quiet for less than bridge_s
// (about 0.7 s), unless another seat is speaking then: someone taking the floor ends the turn at
// once. Pure: times are the voice frames' own.
#pragma once

#include <memory>
#include <span>

#include "mesen/speech/voice_frame.hpp"

namespace mesen::show {

class TurnBridge {
 public:
  TurnBridge(int seats, double bridge_s);

  // One hop's voice frames (one per seat) at time now_s: whether each seat holds a turn.
  std::span<const bool> update(double now_s, std::span<const speech::VoiceFrame> frames);

 private:
  double bridge_s_;
  int seats_;
  std::unique_ptr<bool[]> turn_;  // per seat (vector<bool> gives no span)
};

}  // namespace mesen::show
