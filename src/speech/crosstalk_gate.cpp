// Leakage learning and removal across mics (see crosstalk_gate.hpp). The level difference of
// mic k over mic j has two clusters: j talking (leakage of j into k) and k talking (k's own
// voice, at least 12 dB higher since leakage is at least 6 dB down each way). A sign-step
// median tracker restricted to the lower cluster learns the first.
#include "mesen/speech/crosstalk_gate.hpp"

#include <algorithm>

#include "mesen/speech/frame_power.hpp"

namespace mesen::speech {

CrosstalkGate::CrosstalkGate(int channels, CrosstalkGateConfig config)
    : channels_(channels),
      config_(config),
      leakage_db_(static_cast<std::size_t>(channels) * channels, config.initial_leakage_db),
      previous_power_(channels, 0.0) {}

void CrosstalkGate::push(std::span<const double> power, std::span<const double> floor_power,
                         std::span<double> own_power) {
  const int n = channels_;
  for (int k = 0; k < n; ++k) {
    double leak = 0.0;
    for (int j = 0; j < n; ++j) {
      if (j == k) continue;
      // The delay (2–6 ms) smears a sound of mic j over this frame and the last one.
      const double reference = std::max(power[j], previous_power_[j]);
      leak += reference * db_to_power(leakage_db_[k * n + j] + config_.safety_margin_db);
    }
    own_power[k] = std::max(0.0, power[k] - leak - floor_power[k]);
  }
  // Learn after using, so a frame never explains itself away.
  for (int k = 0; k < n; ++k) {
    for (int j = 0; j < n; ++j) {
      if (j == k) continue;
      if (power_to_db(power[j] / std::max(floor_power[j], 1e-12)) < config_.learn_min_snr_db) continue;
      const double difference_db = power_to_db(power[k]) - power_to_db(power[j]);
      double& estimate = leakage_db_[k * n + j];
      if (difference_db > estimate + config_.learn_window_db) continue;  // k's own voice
      estimate += difference_db > estimate ? config_.learn_step_db : -config_.learn_step_db;
    }
  }
  for (int k = 0; k < n; ++k) previous_power_[k] = power[k];
}

}  // namespace mesen::speech
