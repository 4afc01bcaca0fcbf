// Leakage learning and removal across mics (see crosstalk_gate.hpp). While either of two mics
// is loud, their level difference dB(P_k) − dB(P_j) falls in one of two clusters: j talking
// (the leakage of j into k) or k talking (minus the leakage of k into j); they lie at least
// 12 dB apart since leakage is at least 6 dB down each way, whatever the mics' gains. An online
// two-means in one dimension learns both; overlap frames fall between and barely move them.
#include "mesen/speech/crosstalk_gate.hpp"

#include <algorithm>
#include <cmath>

#include "mesen/speech/frame_power.hpp"

namespace mesen::speech {

CrosstalkGate::CrosstalkGate(int channels, CrosstalkGateConfig config)
    : channels_(channels),
      config_(config),
      pairs_(static_cast<std::size_t>(channels) * channels,
             PairClusters{-config.initial_separation_db, config.initial_separation_db, 0, 0}),
      previous_power_(channels, 0.0) {}

void CrosstalkGate::remove_leakage(std::span<const double> power, std::span<const double> previous_power,
                                   std::span<const double> floor_power, std::span<double> own_power) const {
  const int n = channels_;
  for (int k = 0; k < n; ++k) {
    double leak = 0.0;
    for (int j = 0; j < n; ++j) {
      if (j == k) continue;
      // The delay (2–6 ms) smears a sound of mic j over this frame and the last one.
      const double reference = std::max(power[j], previous_power[j]);
      leak += reference * db_to_power(leakage_db(k, j) + config_.safety_margin_db);
    }
    own_power[k] = std::max(0.0, power[k] - leak - floor_power[k]);
  }
}

void CrosstalkGate::push(std::span<const double> power, std::span<const double> floor_power,
                         std::span<double> own_power) {
  const int n = channels_;
  remove_leakage(power, previous_power_, floor_power, own_power);
  // Learn after using, so a frame never explains itself away.
  for (int j = 0; j < n; ++j) {
    for (int k = j + 1; k < n; ++k) {
      const double snr_j = power_to_db(power[j] / std::max(floor_power[j], 1e-12));
      const double snr_k = power_to_db(power[k] / std::max(floor_power[k], 1e-12));
      if (std::max(snr_j, snr_k) < config_.learn_min_snr_db) continue;
      const double difference_db = power_to_db(power[k]) - power_to_db(power[j]);
      PairClusters& c = pair(j, k);
      const bool low = std::fabs(difference_db - c.low_db) <= std::fabs(difference_db - c.high_db);
      double& centre = low ? c.low_db : c.high_db;
      int& count = low ? c.low_count : c.high_count;
      ++count;
      centre += std::max(config_.learn_rate, 1.0 / count) * (difference_db - centre);
    }
  }
  for (int k = 0; k < n; ++k) previous_power_[k] = power[k];
}

double CrosstalkGate::leakage_db(int k, int j) const {
  // k hears j at the low cluster of (k over j); j hears k at minus the high one.
  return j < k ? pair(j, k).low_db : -pair(k, j).high_db;
}

}  // namespace mesen::speech
