// The conversation half of the show (DESIGN.md, show/: speech → gaze → AvatarPose): each seat's
// mic through the speaker detector every 10 ms, speech states from who speaks, and one gaze
// controller per seat (a turn held through its short pauses first). It runs on the audio's own clock, hop by hop: time is the number of hops
// pushed, nothing reads a clock, and the same audio and seed give the same gaze.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "mesen/gaze/gaze_controller.hpp"
#include "mesen/gaze/preset.hpp"
#include "mesen/gaze/speech_states.hpp"
#include "mesen/show/gaze_seats.hpp"
#include "mesen/show/turn_bridge.hpp"
#include "mesen/speech/speaker_detector.hpp"

namespace mesen::show {

struct ConversationSetup {
  std::vector<GazeSeat> seats;  // one per mic, in mic order
  int sample_rate_hz = 48000;
  gaze::GazePreset preset = gaze::preset_natural();
  std::vector<gaze::GazePreset> presets;  // per seat, over `preset`; missing seats get `preset`
  std::vector<gaze::Personality> personalities;  // per seat; missing seats get the default
  std::uint64_t seed = 1;
  std::optional<glm::dvec3> camera_world_m;  // the broadcast camera, for camera awareness
  // A turn is held through pauses of the voice shorter than this (TurnBridge); 0: not bridged.
  double bridge_pauses_s = 0.7;
};

class ConversationDriver {
 public:
  explicit ConversationDriver(ConversationSetup setup);

  int hop_samples() const { return detector_.hop_samples(); }
  double hop_s() const;
  // hops[k]: exactly hop_samples() new samples of seat k's mic: one detector frame, then every
  // gaze controller advanced by one hop.
  void push(std::span<const std::span<const float>> hops);
  // The same from each seat's MicFrame, measured where its mic is (one per seat).
  void push_frames(std::span<const speech::MicFrame> mics);

  double now_s() const;  // the end of the last hop pushed
  std::span<const speech::VoiceFrame> voice() const { return voice_; }  // the last hop's, per seat
  std::span<const gaze::GazeOutput> gaze() const { return gaze_; }      // after the last hop, per seat
  gaze::SpeechState state(int seat) const { return tracker_.state(seat); }
  const gaze::Personality& personality(int seat) const { return controllers_.at(size_t(seat)).personality(); }
  // Seat's α, β, σ from its next gaze shift on (the operator's console).
  void set_personality(int seat, const gaze::Personality& personality) { controllers_.at(size_t(seat)).set_personality(personality); }
  const gaze::GazePreset& preset(int seat) const { return controllers_.at(size_t(seat)).preset(); }
  // Seat's gaze preset (and its speech states' turn-yielding) from now on (the operator's console).
  void set_preset(int seat, const gaze::GazePreset& preset);

 private:
  void advance(std::span<const speech::VoiceFrame> frames);  // speech states and gaze by one hop

  ConversationSetup setup_;
  speech::SpeakerDetector detector_;
  gaze::SpeechStateTracker tracker_;
  TurnBridge bridge_;
  std::vector<gaze::GazeController> controllers_;
  std::vector<gaze::SeatPoints> points_;
  std::vector<speech::VoiceFrame> voice_;
  std::vector<gaze::GazeOutput> gaze_;
  long hops_ = 0;
};

}  // namespace mesen::show
