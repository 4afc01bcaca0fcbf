// What the speech layer says about one seat every 10 ms (DESIGN.md "VoiceFrame").
#pragma once

#include <array>

namespace mesen::speech {

inline constexpr double kFrameS = 0.010;  // one decision every 10 ms

// VRM 1.0 viseme expression names, in this order.
enum class Viseme { Aa, Ih, Ou, Ee, Oh };
inline constexpr int kVisemeCount = 5;

struct VoiceFrame {
  double t_s = 0.0;            // start of the frame
  double level_dbfs = -120.0;  // the seat's mic, full band
  double noise_floor_dbfs = -120.0;
  double own_snr_db = 0.0;     // the seat's own voice over the noise floor, crosstalk removed
  double high_snr_db = 0.0;    // the same above 3 kHz (its own floor, its own crosstalk gate)
  bool speaking = false;       // after VAD, crosstalk gate and hangover (live: what gaze uses)
  // The end of the last frame with the seat's own voice over the VAD's off threshold: when a
  // hangover runs out, the utterance is known to have ended here (the offset's timestamp is
  // exact, its announcement comes a hangover later).
  double voiced_until_s = 0.0;
  std::array<float, kVisemeCount> visemes{};  // aa ih ou ee oh, 0..1
};

}  // namespace mesen::speech
