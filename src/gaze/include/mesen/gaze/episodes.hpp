// Fukayama's two-state process (GAZE_MODEL.md §2): look-at-partner episodes of mean L and
// averted episodes of mean A = L (1 − R) / R, so R is the share of time and L the mean look.
#pragma once

#include "mesen/random/rng.hpp"

namespace mesen::gaze {

// Episode length = floor + Gamma(shape, θ), θ chosen so the mean is exact. [ours]
struct EpisodeLaw {
  double floor_ms = 150.0;
  double gamma_shape = 4.0;
};

// The floor actually used for a mean: at most half the mean, so short means stay exact.
double effective_floor_ms(double mean_ms, const EpisodeLaw& law);

// Mean averted length for gaze amount R and mean look L: A = L (1 − R) / R.
double mean_averted_ms(double share_R, double mean_look_ms);

// A whole episode with the given mean.
double draw_episode_ms(double mean_ms, const EpisodeLaw& law, random::Rng& rng);

// The remaining length of the episode in progress at a random moment (residual life): a
// length-biased episode times U(0, 1). For floor + Gamma(k, θ) the length-biased law is
// floor + Gamma(k, θ) with probability floor/mean, else floor + Gamma(k + 1, θ): exact.
double draw_residual_ms(double mean_ms, const EpisodeLaw& law, random::Rng& rng);

}  // namespace mesen::gaze
