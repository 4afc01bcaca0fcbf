// The crosstalk gate: each mic also hears the other people (6–30 dB down, a few ms late), so
// a per-channel VAD fires on every channel when one person talks. The gate learns, per pair of
// mics, how loud person j arrives in mic k relative to j's own mic (the leakage), and takes
// that predicted leakage out of mic k's power before k's VAD sees it.
#pragma once

#include <span>
#include <vector>

namespace mesen::speech {

struct CrosstalkGateConfig {
  double learn_min_snr_db = 15.0;  // learn k←j only while mic j is this far over its floor
  double learn_window_db = 6.0;    // frames more than this over the estimate are k's own voice
  double learn_step_db = 0.2;      // per frame, toward the cluster's median
  double safety_margin_db = 4.0;   // leakage is predicted this much louder than learned
  double initial_leakage_db = 0.0;
};

class CrosstalkGate {
 public:
  CrosstalkGate(int channels, CrosstalkGateConfig config = {});

  // One frame: each mic's power (mean square) and noise floor power. Returns each mic's own
  // voice power above the floor, with the other mics' predicted leakage removed (≥ 0).
  void push(std::span<const double> power, std::span<const double> floor_power, std::span<double> own_power);

  // Learned leakage of mic j into mic k, in dB (mic k's power over mic j's while only j speaks).
  double leakage_db(int k, int j) const { return leakage_db_[k * channels_ + j]; }

 private:
  int channels_;
  CrosstalkGateConfig config_;
  std::vector<double> leakage_db_;
  std::vector<double> previous_power_;
};

}  // namespace mesen::speech
