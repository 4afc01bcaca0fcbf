// One seat's voice activity decision from its own-voice SNR (after the crosstalk gate):
// hysteresis, confirmation, hangover.
#pragma once

namespace mesen::speech {

struct VadConfig {
  double on_snr_db = 8.0;       // a frame this far over the floor starts speech
  double off_snr_db = 4.0;      // speech goes on while frames stay over this
  int confirm_frames = 3;       // frames over off_snr_db before the hangover applies
  double hangover_s = 0.25;     // speech holds this long after the last frame over off_snr_db
};

class Vad {
 public:
  explicit Vad(VadConfig config = {}) : config_(config) {}

  // One 10 ms frame; returns the speaking flag for it.
  bool push(double own_snr_db);
  bool speaking() const { return speaking_; }

 private:
  VadConfig config_;
  bool speaking_ = false;
  int frames_over_ = 0;      // frames over off in the current segment
  int frames_since_over_ = 0;
};

}  // namespace mesen::speech
