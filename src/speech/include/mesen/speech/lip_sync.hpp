// Lip sync from one seat's own mic: mouth openness from its voice's energy, the vowel from the
// spectral shape (formants F1, F2 by linear prediction, matched against per-vowel formant
// templates), smoothed. Weights for VRM 1.0's aa, ih, ou, ee, oh.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "mesen/speech/voice_frame.hpp"

namespace mesen::speech {

struct Formants {
  double f1_hz = 0.0;
  double f2_hz = 0.0;
  bool found = false;
};

// F1 and F2 of a frame sampled at sample_rate_hz (expects 20–40 ms of voiced speech).
Formants estimate_formants(std::span<const float> frame, int sample_rate_hz);

// Vowel shares (sum 1) for formants, against average adult templates (Peterson & Barney 1952).
std::array<float, kVisemeCount> vowel_weights(const Formants& formants);

using VowelShares = std::array<float, kVisemeCount>;  // all 0: no vowel found

// The last 30 ms of a mic, decimated for formant analysis, and the vowel heard in them. Apart
// from the mouth (LipSync) so that it can run where the mic is (a participant's PC), and only its
// answer cross the network.
class VowelListener {
 public:
  explicit VowelListener(int sample_rate_hz);
  void push(std::span<const float> hop);  // any length: one longer than 30 ms keeps its newest part
  VowelShares vowel() const;              // of the last 30 ms

 private:
  int decimation_;
  int analysis_rate_hz_;
  std::vector<float> history_;  // the last 30 ms at the analysis rate
};

class LipSync {
 public:
  explicit LipSync(int sample_rate_hz);

  // One 10 ms hop of the seat's own mic, whether the seat speaks, and its own-voice SNR.
  std::array<float, kVisemeCount> push(std::span<const float> hop, bool speaking, double own_snr_db);
  // The same from a vowel heard elsewhere (VowelListener::vowel of the same hop).
  std::array<float, kVisemeCount> push_vowel(const VowelShares& vowel, bool speaking, double own_snr_db);

 private:
  VowelListener listener_;
  std::array<float, kVisemeCount> smoothed_{};
  std::array<float, kVisemeCount> last_vowel_{};  // kept through unvoiced frames
};

}  // namespace mesen::speech
