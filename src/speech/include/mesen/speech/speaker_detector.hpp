// Who is speaking, every 10 ms, from one mic per seat: frame power → noise floor → crosstalk
// gate → VAD per seat, and lip-sync weights from each seat's own mic. The high band (above
// 3 kHz) has a noise floor of its own, and the leakage the gate learns on the full band is taken
// out of it too; the VAD takes whichever band says more (less a margin for the high band): an
// unvoiced fricative that starts a turn ("So…") under a room's low rumble is found at once, not
// at its vowel. Time comes in with the
// samples (frame index × 10 ms); nothing here reads a clock.
#pragma once

#include <span>
#include <vector>

#include "mesen/speech/crosstalk_gate.hpp"
#include "mesen/speech/frame_power.hpp"
#include "mesen/speech/lip_sync.hpp"
#include "mesen/speech/mic_frame.hpp"
#include "mesen/speech/noise_floor.hpp"
#include "mesen/speech/vad.hpp"
#include "mesen/speech/voice_activity.hpp"
#include "mesen/speech/voice_frame.hpp"
#include "mesen/speech/audio_clip.hpp"

namespace mesen::speech {

struct DetectorConfig {
  CrosstalkGateConfig gate;
  VadConfig vad;
  double noise_window_s = 3.0;
  double min_floor_dbfs = -100.0;  // digital silence does not make every sound speech
  bool gate_enabled = true;        // off: each channel on its own (for comparison)
  bool lip_sync = true;
  bool high_band = true;             // off: the full band alone (for comparison)
  // The high band must be this much further over its floor than the full band. 0 measured best
  // (tests/speech/vad_targets_test.cpp: onsets p95 90 → 70 ms under pink noise, 82 → 20 ms under
  // brown, crosstalk false alarms unchanged within 0.05%); 3 and 6 dB give back part of the gain.
  double high_band_margin_db = 0.0;
  double end_pad_s = 0.03;  // detect(): an utterance ends this long after its last voiced frame
};

class SpeakerDetector {
 public:
  SpeakerDetector(int seats, int sample_rate_hz, DetectorConfig config = {});

  int hop_samples() const { return hop_; }
  // hops[k]: exactly hop_samples() new samples of seat k's mic (another length throws
  // std::invalid_argument: a caller's bug). Returns one frame per seat.
  std::span<const VoiceFrame> push(std::span<const std::span<const float>> hops);
  // The same from each seat's MicFrame, measured elsewhere (MicAnalyser: the same numbers as push
  // from the same hops). frames.size() must be the seat count (else std::invalid_argument).
  std::span<const VoiceFrame> push_frames(std::span<const MicFrame> frames);

 private:
  // From power_now_ and high_power_now_: floors, gate, VAD; then each seat's lips by lips(k).
  template <typename Lips>
  std::span<const VoiceFrame> decide(Lips lips);

  int seats_;
  int hop_;
  DetectorConfig config_;
  long frame_ = 0;
  std::vector<FramePower> power_;
  std::vector<NoiseFloor> floor_;
  CrosstalkGate gate_;
  std::vector<Vad> vad_;
  std::vector<LipSync> lips_;
  std::vector<double> power_now_, floor_now_, own_now_;
  std::vector<bool> heard_now_;  // push_frames: a frame that never came is not pushed to the floors
  std::vector<NoiseFloor> high_floor_;
  std::vector<double> high_power_now_, high_previous_power_, high_floor_now_, high_own_now_;
  std::vector<OthersSpeech> others_;
  std::vector<long> onset_frame_;
  std::vector<VoiceFrame> frames_;
};

// Runs the detector over a whole clip (one channel per seat): every frame, and the speech
// intervals per seat: each from its live onset to its last voiced frame (+ end_pad_s), the
// offset's exact time, known once the hangover has run out.
struct Detection {
  std::vector<std::vector<VoiceFrame>> frames;  // [seat][frame]
  VoiceActivity activity;
};
Detection detect(const AudioClip& clip, const DetectorConfig& config = {});

// Speech intervals from per-frame flags (frame i covers [i, i + 1) × 10 ms).
VoiceActivity activity_from_flags(const std::vector<std::vector<bool>>& flags, double frame_s);

}  // namespace mesen::speech
