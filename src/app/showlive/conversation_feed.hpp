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
#include "mesen/speech/mic_frame.hpp"

namespace mesen::app {

class ConversationFeed {
 public:
  // clip: read_conversation's; one channel per seat of setup.
  ConversationFeed(speech::AudioClip clip, show::ConversationSetup setup);

  // A seat's mic live instead of from the file (any number of seats): read fills one hop and says
  // whether it could (false: that hop is silence, as a mic that is down or behind).
  using LiveRead = std::function<bool(std::span<float>)>;
  void set_live_seat(int seat, LiveRead read);

  // A seat's mic measured at its performer's PC (the show file's source = "participant"): its
  // frames come with its tracking (offer, with the show time they arrived), numbered by the
  // studio's 10 ms frames. The gate needs every mic at once, so a frame waits until each remote
  // seat that is sending has given it, as long past its end as frames have lately been arriving
  // (a decaying maximum) and never more than wait_cap_s (0, the virtual clock's: no wait, the step
  // has them all); a frame that never comes is the seat's previous one again (three at most),
  // then unheard (speech::MicFrame::heard: the seat quiet, its noise floor held).
  void set_remote_seat(int seat);
  void set_wait_cap_s(double cap_s) { wait_cap_s_ = cap_s; }
  void offer(int seat, uint32_t first_frame, std::span<const speech::MicFrame> frames, double arrived_s);
  struct RemoteCounts {
    uint64_t received = 0, late = 0, concealed = 0;  // late: came after its frame had gone in
  };
  double wait_s() const;  // how long a frame waits now for the remote mics
  const RemoteCounts& remote_counts(int seat) const { return remote_.at(size_t(seat)).counts; }
  bool remote(int seat) const { return remote_.at(size_t(seat)).on; }

  // Told every hop as it goes in, each seat's mic (the recording's sound; a remote seat's is silence).
  using HopListener = std::function<void(std::span<const std::span<const float>>)>;
  void on_hop(HopListener listener) { hop_listener_ = std::move(listener); }

  // Pushes every whole hop that ends at or before time_s (and whose remote frames have come, or
  // waited long enough). Times must not go back.
  void advance_to(double time_s);
  double length_s() const { return clip_.length_s(); }
  const show::ConversationDriver& driver() const { return driver_; }
  void set_personality(int seat, const gaze::Personality& personality) { driver_.set_personality(seat, personality); }
  void set_preset(int seat, const gaze::GazePreset& preset) { driver_.set_preset(seat, preset); }
  bool started() const { return hops_ > 0; }  // before the first hop nobody has looked or spoken

 private:
  struct Remote {
    bool on = false;
    std::vector<speech::MicFrame> ring;  // frame f at f % size
    std::vector<int64_t> ring_frame;     // which frame each slot holds (−1: none)
    int64_t newest = -1;
    speech::MicFrame last{.heard = false};  // the last one pushed (concealment)
    int missing_run = 0;
    RemoteCounts counts;
  };
  bool waits_for_remote(long frame, double time_s) const;
  speech::MicFrame remote_frame(Remote& r, long frame);

  speech::AudioClip clip_;
  std::vector<speech::AudioClip> mics_;
  show::ConversationDriver driver_;
  std::vector<float> silence_;
  std::vector<LiveRead> live_read_;          // per seat; empty: from the file
  std::vector<std::vector<float>> live_hop_;  // per seat
  std::vector<std::span<const float>> spans_;
  HopListener hop_listener_;
  long hops_ = 0;
  std::vector<Remote> remote_;
  bool any_remote_ = false;
  double wait_cap_s_ = 0.0;
  double lateness_s_ = 0.0;  // the decaying maximum of frames' arrival after their end
  std::vector<speech::MicAnalyser> analysers_;  // with a remote seat: every local mic measured here
  std::vector<speech::MicFrame> frames_;
};

}  // namespace mesen::app
