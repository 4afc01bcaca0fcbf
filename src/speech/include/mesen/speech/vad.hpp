// One seat's voice activity decision from its own-voice SNR (after the crosstalk gate):
// hysteresis, confirmation, hangover.
#pragma once

namespace mesen::speech {

struct VadConfig {
  double on_snr_db = 7.0;       // a frame this far over the floor starts speech
  double off_snr_db = 3.0;      // speech goes on while frames stay over this
  int confirm_frames = 3;       // frames over off_snr_db before the hangover applies
  double hangover_s = 0.25;     // speech holds this long after the last frame over off_snr_db
  // The hangover ends early when another seat began speaking after this mic went quiet, and it
  // has been quiet this long: the floor has passed on (a turn change, not a pause), and holding
  // it would be crosstalk. An overlap that began earlier does not count.
  int yield_after_frames = 2;
  // While another seat speaks (an overlap ending), the hangover is this short: long enough for
  // word gaps, short of the crosstalk a full hangover would add at every turn's end.
  double overlap_hangover_s = 0.08;
};

// What the other seats did, as this seat's hangover needs it.
enum class OthersSpeech {
  Silent,      // nobody else speaks
  Speaking,    // someone else speaks, and began before this seat went quiet
  TookFloor,   // someone else began speaking after this seat's last loud frame
};

class Vad {
 public:
  explicit Vad(VadConfig config = {}) : config_(config) {}

  // One 10 ms frame; returns the speaking flag for it. others: the other seats in the previous
  // frame (see quiet_frames() for "after this seat went quiet").
  bool push(double own_snr_db, OthersSpeech others = OthersSpeech::Silent);
  bool speaking() const { return speaking_; }
  int quiet_frames() const { return frames_since_over_; }  // frames since the last one over off

 private:
  VadConfig config_;
  bool speaking_ = false;
  int frames_over_ = 0;      // frames over off in the current segment
  int frames_since_over_ = 0;
};

}  // namespace mesen::speech
