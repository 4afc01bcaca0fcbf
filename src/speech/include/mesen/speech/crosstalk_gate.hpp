// The crosstalk gate: each mic also hears the other people (6–30 dB down, a few ms late), so
// a per-channel VAD fires on every channel when one person talks. The gate learns, per pair of
// mics, how loud person j arrives in mic k relative to j's own mic (the leakage), and takes
// that predicted leakage out of mic k's power before k's VAD sees it.
#pragma once

#include <span>
#include <vector>

namespace mesen::speech {

struct CrosstalkGateConfig {
  double learn_min_snr_db = 15.0;  // learn a pair only while one of its mics is this far over its floor
  double learn_rate = 0.02;        // per frame, of the way to the frame's level difference (after 1/rate frames;
                                   // before, a plain running mean, so the first turn is learnt at once)
  double safety_margin_db = 4.0;   // leakage is predicted this much louder than learned
  double initial_separation_db = 10.0;  // the two clusters start at ±this
};

class CrosstalkGate {
 public:
  CrosstalkGate(int channels, CrosstalkGateConfig config = {});

  // One frame: each mic's power (mean square) and noise floor power. Returns each mic's own
  // voice power above the floor, with the other mics' predicted leakage removed (≥ 0).
  void push(std::span<const double> power, std::span<const double> floor_power, std::span<double> own_power);
  // The leakage learned so far taken out of another band's powers (the coupling between mics is a
  // gain and a delay, the same in every band), without learning from them: previous_power is
  // that band's powers of the frame before.
  void remove_leakage(std::span<const double> power, std::span<const double> previous_power,
                      std::span<const double> floor_power, std::span<double> own_power) const;

  // Learned leakage of mic j into mic k, in dB (mic k's power over mic j's while only j speaks).
  double leakage_db(int k, int j) const;

 private:
  // Per pair j < k, the two clusters of dB(P_k) − dB(P_j): low = j talking, high = k talking.
  struct PairClusters {
    double low_db;
    double high_db;
    int low_count = 0;   // frames assigned so far: the first ones average, then a slow EMA
    int high_count = 0;
  };
  PairClusters& pair(int a, int b) { return pairs_[a * channels_ + b]; }
  const PairClusters& pair(int a, int b) const { return pairs_[a * channels_ + b]; }

  int channels_;
  CrosstalkGateConfig config_;
  std::vector<PairClusters> pairs_;  // used for a < b
  std::vector<double> previous_power_;
};

}  // namespace mesen::speech
