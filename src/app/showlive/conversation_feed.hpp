// The show's conversation pipeline fed from a recorded conversation as the show's time goes on:
// every seat's mic from its channel of the file, hop by hop up to the frame's time (silence after
// the file's end), so the seats the file plays talk and look as they did, and the performer's own
// seat, when its mic is the file's too, gets its gaze and mouth the same way.
#pragma once

#include <functional>
#include <span>
#include <string>
#include <vector>

#include "mesen/show/conversation_driver.hpp"
#include "mesen/speech/audio_file.hpp"

namespace mesen::app {

class ConversationFeed {
 public:
  // clip: read_conversation's; one channel per seat of setup.
  ConversationFeed(speech::AudioClip clip, show::ConversationSetup setup);

  // A seat's mic live instead of from the file (any number of seats): read fills one hop and says
  // whether it could (false: that hop is silence, as a mic that is down or behind).
  using LiveRead = std::function<bool(std::span<float>)>;
  void set_live_seat(int seat, LiveRead read);

  // Told every hop as it goes in, each seat's mic (the recording's sound).
  using HopListener = std::function<void(std::span<const std::span<const float>>)>;
  void on_hop(HopListener listener) { hop_listener_ = std::move(listener); }

  // Pushes every whole hop that ends at or before time_s. Times must not go back.
  void advance_to(double time_s);
  double length_s() const { return clip_.length_s(); }
  const show::ConversationDriver& driver() const { return driver_; }
  void set_personality(int seat, const gaze::Personality& personality) { driver_.set_personality(seat, personality); }
  void set_preset(int seat, const gaze::GazePreset& preset) { driver_.set_preset(seat, preset); }
  bool started() const { return hops_ > 0; }  // before the first hop nobody has looked or spoken

 private:
  speech::AudioClip clip_;
  std::vector<speech::AudioClip> mics_;
  show::ConversationDriver driver_;
  std::vector<float> silence_;
  std::vector<LiveRead> live_read_;          // per seat; empty: from the file
  std::vector<std::vector<float>> live_hop_;  // per seat
  std::vector<std::span<const float>> spans_;
  HopListener hop_listener_;
  long hops_ = 0;
};

}  // namespace mesen::app
