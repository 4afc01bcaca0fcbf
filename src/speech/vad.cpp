// Hysteresis and hangover (see vad.hpp). A single loud frame (a click, a cough's edge) that is
// not confirmed ends at once, so it costs 10 ms and not a whole hangover.
#include "mesen/speech/vad.hpp"

#include <cmath>

namespace mesen::speech {

bool Vad::push(double own_snr_db, OthersSpeech others) {
  const double hangover_s = others == OthersSpeech::Silent ? config_.hangover_s
                            : others == OthersSpeech::Speaking ? config_.overlap_hangover_s
                                                               : 0.010 * config_.yield_after_frames;
  const int hangover_frames = static_cast<int>(std::lround(hangover_s / 0.010));
  if (!speaking_) {
    if (own_snr_db >= config_.on_snr_db) {
      speaking_ = true;
      frames_over_ = 1;
      frames_since_over_ = 0;
    }
    return speaking_;
  }
  if (own_snr_db >= config_.off_snr_db) {
    ++frames_over_;
    frames_since_over_ = 0;
    return true;
  }
  ++frames_since_over_;
  const bool confirmed = frames_over_ >= config_.confirm_frames;
  if (!confirmed || frames_since_over_ > hangover_frames) {
    speaking_ = false;
    frames_over_ = 0;
  }
  return speaking_;
}

}  // namespace mesen::speech
