// Pins the episode lengths of Fukayama's two-state process (GAZE_MODEL.md §2): exact means, the
// floor, A = L (1 − R) / R, and the residual-life draw that makes a state's first moment stationary.
#include <algorithm>
#include <cmath>
#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mesen/gaze/episodes.hpp"
#include "mesen/random/rng.hpp"

namespace mesen::gaze {
namespace {

constexpr int kDraws = 200000;

// Moments of X = f + Gamma(k, θ) with θ chosen so E[X] = mean: E[G^n] = k (k+1) … (k+n−1) θ^n.
struct Moments {
  double m1, m2, m3;
};
Moments floor_gamma_moments(double mean_ms, double floor_ms, double k) {
  const double theta = (mean_ms - floor_ms) / k;
  const double g1 = k * theta;
  const double g2 = k * (k + 1.0) * theta * theta;
  const double g3 = k * (k + 1.0) * (k + 2.0) * theta * theta * theta;
  const double f = floor_ms;
  return {f + g1, f * f + 2.0 * f * g1 + g2, f * f * f + 3.0 * f * f * g1 + 3.0 * f * g2 + g3};
}

TEST(Episodes, EffectiveFloorIsTheLawsFloorForLongMeans) {
  const EpisodeLaw law;  // 150 ms floor, GAZE_MODEL.md §2
  EXPECT_DOUBLE_EQ(effective_floor_ms(1500.0, law), 150.0);
  EXPECT_DOUBLE_EQ(effective_floor_ms(1000.0, law), 150.0);
  EXPECT_DOUBLE_EQ(effective_floor_ms(300.0, law), 150.0);
}

TEST(Episodes, EffectiveFloorIsAtMostHalfTheMean) {
  const EpisodeLaw law;
  EXPECT_DOUBLE_EQ(effective_floor_ms(200.0, law), 100.0);
  EXPECT_DOUBLE_EQ(effective_floor_ms(130.0, law), 65.0);
  EXPECT_DOUBLE_EQ(effective_floor_ms(0.0, law), 0.0);
  EXPECT_DOUBLE_EQ(effective_floor_ms(-10.0, law), 0.0);
  EXPECT_DOUBLE_EQ(effective_floor_ms(1000.0, EpisodeLaw{-5.0, 4.0}), 0.0);
}

TEST(Episodes, MeanAvertedFollowsFromRAndL) {
  EXPECT_NEAR(mean_averted_ms(0.75, 1500.0), 500.0, 1e-9);   // GAZE_MODEL.md §2
  EXPECT_NEAR(mean_averted_ms(0.5, 1000.0), 1000.0, 1e-9);   // GAZE_MODEL.md §2
  EXPECT_NEAR(mean_averted_ms(0.75, 1000.0), 1000.0 / 3.0, 1e-9);
  EXPECT_NEAR(mean_averted_ms(0.15, 800.0), 800.0 * 0.85 / 0.15, 1e-9);
  EXPECT_NEAR(mean_averted_ms(1.0, 1500.0), 0.0, 1e-9);
  for (double r : {0.1, 0.4, 0.75, 0.92})  // R is then the share of time: L / (L + A)
    EXPECT_NEAR(1000.0 / (1000.0 + mean_averted_ms(r, 1000.0)), r, 1e-12);
}

struct LawCase {
  double mean_ms;
  EpisodeLaw law;
  std::string name;
};
void PrintTo(const LawCase& c, std::ostream* os) {
  *os << "mean " << c.mean_ms << " ms, floor " << c.law.floor_ms << " ms, shape " << c.law.gamma_shape;
}

class EpisodeDraws : public ::testing::TestWithParam<LawCase> {};

TEST_P(EpisodeDraws, EpisodeMeanIsExactAndNeverBelowTheFloor) {
  const LawCase& c = GetParam();
  random::Rng rng(0x5eed0001);
  const double floor = effective_floor_ms(c.mean_ms, c.law);
  double sum = 0.0;
  double least = 1e300;
  for (int i = 0; i < kDraws; ++i) {
    const double x = draw_episode_ms(c.mean_ms, c.law, rng);
    sum += x;
    least = std::min(least, x);
  }
  EXPECT_NEAR(sum / kDraws, c.mean_ms, 0.01 * c.mean_ms);
  EXPECT_GE(least, floor);
}

TEST_P(EpisodeDraws, ResidualMeanIsTheResidualLifeMean) {
  // Residual life at a random moment: E[X²] / (2 E[X]).
  const LawCase& c = GetParam();
  const double floor = effective_floor_ms(c.mean_ms, c.law);
  const Moments m = floor_gamma_moments(c.mean_ms, floor, c.law.gamma_shape);
  ASSERT_NEAR(m.m1, c.mean_ms, 1e-9 * c.mean_ms);
  const double expected = m.m2 / (2.0 * m.m1);
  random::Rng rng(0x5eed0002);
  double sum = 0.0;
  double least = 1e300;
  for (int i = 0; i < kDraws; ++i) {
    const double x = draw_residual_ms(c.mean_ms, c.law, rng);
    sum += x;
    least = std::min(least, x);
  }
  EXPECT_NEAR(sum / kDraws, expected, 0.015 * expected);
  EXPECT_GE(least, 0.0);  // a residual may be shorter than the floor: the episode began earlier
}

TEST_P(EpisodeDraws, ResidualSecondMomentMatchesLengthBiasedLaw) {
  // E[residual²] = E[X³] / (3 E[X]): pins the shape of the length-biased law, not only its mean.
  const LawCase& c = GetParam();
  const double floor = effective_floor_ms(c.mean_ms, c.law);
  const Moments m = floor_gamma_moments(c.mean_ms, floor, c.law.gamma_shape);
  const double expected = m.m3 / (3.0 * m.m1);
  random::Rng rng(0x5eed0003);
  double sum2 = 0.0;
  for (int i = 0; i < kDraws; ++i) {
    const double x = draw_residual_ms(c.mean_ms, c.law, rng);
    sum2 += x * x;
  }
  EXPECT_NEAR(sum2 / kDraws, expected, 0.03 * expected);
}

INSTANTIATE_TEST_SUITE_P(
    Episodes, EpisodeDraws,
    ::testing::Values(LawCase{1500.0, EpisodeLaw{}, "look1500"},
                      LawCase{1000.0, EpisodeLaw{}, "look1000"},
                      LawCase{500.0, EpisodeLaw{}, "avert500"},
                      LawCase{1000.0 / 3.0, EpisodeLaw{}, "avert333"},
                      LawCase{200.0, EpisodeLaw{}, "floorCapped200"},
                      LawCase{130.0, EpisodeLaw{}, "floorCapped130"},
                      LawCase{1000.0, EpisodeLaw{150.0, 1.0}, "shape1"},
                      LawCase{1000.0, EpisodeLaw{150.0, 0.5}, "shapeHalf"},
                      LawCase{1000.0, EpisodeLaw{0.0, 4.0}, "noFloor"}),
    [](const ::testing::TestParamInfo<LawCase>& p) { return p.param.name; });

TEST(Episodes, ConstantLawGivesTheMeanAndAUniformResidual) {
  // gamma_shape 0: every episode is exactly the mean, so the residual is U(0, mean).
  const EpisodeLaw constant{150.0, 0.0};
  random::Rng rng(7);
  double sum = 0.0;
  double most = 0.0;
  for (int i = 0; i < kDraws; ++i) {
    ASSERT_DOUBLE_EQ(draw_episode_ms(800.0, constant, rng), 800.0);
    const double r = draw_residual_ms(800.0, constant, rng);
    sum += r;
    most = std::max(most, r);
  }
  EXPECT_NEAR(sum / kDraws, 400.0, 4.0);
  EXPECT_LT(most, 800.0);
  EXPECT_GT(most, 799.0);
}

TEST(Episodes, ZeroMeanGivesZeroLength) {
  random::Rng rng(3);
  EXPECT_EQ(draw_episode_ms(0.0, EpisodeLaw{}, rng), 0.0);
  EXPECT_EQ(draw_residual_ms(0.0, EpisodeLaw{}, rng), 0.0);
}

}  // namespace
}  // namespace mesen::gaze
