// What one mic says every 10 ms, measured where the mic is: the power of its two bands (what the
// detector needs) and the vowel heard (what the lips need). A mic at a performer's PC takes part
// in the studio's detection through these alone, a few bytes a frame, its sound staying home.
#pragma once

#include <span>

#include "mesen/speech/frame_power.hpp"
#include "mesen/speech/lip_sync.hpp"

namespace mesen::speech {

struct MicFrame {
  double power = 0.0;       // mean square of the last 20 ms, full band (FramePower::push)
  double high_power = 0.0;  // the same above 3 kHz (FramePower::high_band)
  VowelShares vowel{};      // of the last 30 ms (VowelListener::vowel); all 0: none found
  // False for a frame that never came (lost on the network, a mic not yet sending): not silence,
  // which would pull the seat's noise floor down; the detector holds the seat's floor and takes it
  // as quiet.
  bool heard = true;
};

// One mic's frames, hop by hop: the first half of SpeakerDetector::push, to run apart from it.
class MicAnalyser {
 public:
  explicit MicAnalyser(int sample_rate_hz);
  int hop_samples() const { return power_.hop_samples(); }
  // Exactly hop_samples() new samples (another length throws std::invalid_argument).
  MicFrame push(std::span<const float> hop);

 private:
  FramePower power_;
  VowelListener vowel_;
};

}  // namespace mesen::speech
