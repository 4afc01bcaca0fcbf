// Episode lengths with exact means, and the stationary first draw (GAZE_MODEL.md §2).
#include "mesen/gaze/episodes.hpp"

#include <algorithm>

namespace mesen::gaze {

double effective_floor_ms(double mean_ms, const EpisodeLaw& law) {
  return std::clamp(law.floor_ms, 0.0, 0.5 * std::max(mean_ms, 0.0));
}

double mean_averted_ms(double share_R, double mean_look_ms) {
  if (share_R <= 0.0) return mean_look_ms;  // never looks: averted episodes of length L
  if (share_R >= 1.0) return 0.0;           // never averts
  return mean_look_ms * (1.0 - share_R) / share_R;
}

double draw_episode_ms(double mean_ms, const EpisodeLaw& law, random::Rng& rng) {
  if (mean_ms <= 0.0) return 0.0;
  const double floor = effective_floor_ms(mean_ms, law);
  const double rest = mean_ms - floor;
  if (rest <= 0.0 || law.gamma_shape <= 0.0) return mean_ms;
  return floor + rng.gamma(law.gamma_shape, rest / law.gamma_shape);
}

double draw_residual_ms(double mean_ms, const EpisodeLaw& law, random::Rng& rng) {
  if (mean_ms <= 0.0) return 0.0;
  const double floor = effective_floor_ms(mean_ms, law);
  const double rest = mean_ms - floor;
  double biased = mean_ms;  // a constant length is its own length-biased law
  if (rest > 0.0 && law.gamma_shape > 0.0) {
    const double scale = rest / law.gamma_shape;
    const bool floor_part = rng.chance(floor / mean_ms);
    biased = floor + rng.gamma(law.gamma_shape + (floor_part ? 0.0 : 1.0), scale);
  }
  return biased * rng.uniform01();
}

}  // namespace mesen::gaze
