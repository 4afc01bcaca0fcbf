// Pins the seeded random source: repeatable streams, and samplers with the right moments.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mesen/random/rng.hpp"

namespace mesen::random {
namespace {

TEST(Rng, SameSeedGivesTheSameSequence) {
  Rng a(12345);
  Rng b(12345);
  for (int i = 0; i < 10000; ++i) ASSERT_EQ(a.next_u64(), b.next_u64()) << i;
  Rng c(99);
  Rng d(99);
  for (int i = 0; i < 1000; ++i) {
    ASSERT_EQ(c.uniform01(), d.uniform01());
    ASSERT_EQ(c.normal(1.0, 2.0), d.normal(1.0, 2.0));
    ASSERT_EQ(c.gamma(0.7, 3.0), d.gamma(0.7, 3.0));
  }
}

TEST(Rng, DifferentSeedsGiveDifferentSequences) {
  Rng a(1);
  Rng b(2);
  int equal = 0;
  for (int i = 0; i < 1000; ++i) equal += a.next_u64() == b.next_u64() ? 1 : 0;
  EXPECT_EQ(equal, 0);
  Rng zero(0);  // a zero seed must not give the all-zero (stuck) state
  std::set<std::uint64_t> seen;
  for (int i = 0; i < 100; ++i) seen.insert(zero.next_u64());
  EXPECT_EQ(seen.size(), 100u);
}

TEST(Rng, Uniform01StaysInTheHalfOpenUnitInterval) {
  Rng rng(2024);
  const int n = 1000000;
  double sum = 0.0, sum2 = 0.0, least = 1.0, most = 0.0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
    least = std::min(least, u);
    most = std::max(most, u);
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.5, 0.002);
  EXPECT_NEAR(sum2 / n - mean * mean, 1.0 / 12.0, 0.001);
  EXPECT_LT(least, 1e-4);
  EXPECT_GT(most, 1.0 - 1e-4);
}

TEST(Rng, UniformRangeStaysInRange) {
  Rng rng(5);
  double sum = 0.0;
  for (int i = 0; i < 100000; ++i) {
    const double x = rng.uniform(10.0, 25.0);
    ASSERT_GE(x, 10.0);
    ASSERT_LT(x, 25.0);
    sum += x;
  }
  EXPECT_NEAR(sum / 100000, 17.5, 0.05);
}

TEST(Rng, ChanceHitsAtItsProbability) {
  Rng rng(6);
  int hits = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) hits += rng.chance(0.3) ? 1 : 0;
  EXPECT_NEAR(static_cast<double>(hits) / n, 0.3, 0.005);
  for (int i = 0; i < 1000; ++i) {
    ASSERT_FALSE(rng.chance(0.0));
    ASSERT_TRUE(rng.chance(1.0));
  }
}

TEST(Rng, NormalHasItsMeanAndSd) {
  Rng rng(77);
  const int n = 400000;
  double sum = 0.0, sum2 = 0.0;
  int within_one_sd = 0;
  for (int i = 0; i < n; ++i) {
    const double x = rng.normal(3.0, 2.0);
    sum += x;
    sum2 += x * x;
    within_one_sd += std::fabs(x - 3.0) < 2.0 ? 1 : 0;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 3.0, 0.015);
  EXPECT_NEAR(std::sqrt(sum2 / n - mean * mean), 2.0, 0.01);
  EXPECT_NEAR(static_cast<double>(within_one_sd) / n, 0.682689, 0.003);  // erf(1/√2)
}

struct GammaCase {
  double shape;
  double scale;
  std::string name;
};
void PrintTo(const GammaCase& c, std::ostream* os) { *os << "Gamma(" << c.shape << ", " << c.scale << ")"; }

class RngGamma : public ::testing::TestWithParam<GammaCase> {};

TEST_P(RngGamma, MeanIsShapeTimesScaleAndVarianceShapeTimesScaleSquared) {
  const GammaCase& c = GetParam();
  Rng rng(0xabcdef);
  const int n = 400000;
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = rng.gamma(c.shape, c.scale);
    ASSERT_GE(x, 0.0);
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / n;
  const double var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, c.shape * c.scale, 0.01 * c.shape * c.scale);
  EXPECT_NEAR(var, c.shape * c.scale * c.scale, 0.03 * c.shape * c.scale * c.scale);
}

TEST_P(RngGamma, ShareBelowTheMeanMatchesTheExponentialCase) {
  // For shape 1 (exponential) P(X < mean) = 1 − 1/e; for others only check it is a proper law.
  const GammaCase& c = GetParam();
  Rng rng(0x1234);
  const int n = 200000;
  int below = 0;
  for (int i = 0; i < n; ++i) below += rng.gamma(c.shape, c.scale) < c.shape * c.scale ? 1 : 0;
  const double share = static_cast<double>(below) / n;
  if (c.shape == 1.0) {
    EXPECT_NEAR(share, 1.0 - std::exp(-1.0), 0.005);
  } else {
    EXPECT_GT(share, 0.5);  // gamma laws are right-skewed: the median is below the mean
    EXPECT_LT(share, 0.75);
  }
}

INSTANTIATE_TEST_SUITE_P(Rng, RngGamma,
                         ::testing::Values(GammaCase{0.5, 2.0, "shapeHalf"},
                                           GammaCase{1.0, 2.0, "shape1"},
                                           GammaCase{4.0, 2.0, "shape4"},
                                           GammaCase{4.0, 212.5, "episodeLaw"}),
                         [](const ::testing::TestParamInfo<GammaCase>& p) {
                           return p.param.name;
                         });

TEST(Rng, DeriveSeedIsRepeatableAndSeparatesParts) {
  EXPECT_EQ(derive_seed(42, 3), derive_seed(42, 3));
  std::set<std::uint64_t> seeds;
  for (std::uint64_t seed : {0ULL, 1ULL, 42ULL})
    for (std::uint64_t part = 0; part < 16; ++part) seeds.insert(derive_seed(seed, part));
  EXPECT_EQ(seeds.size(), 48u);
  // Streams from neighbouring parts do not start alike.
  Rng a(derive_seed(42, 0));
  Rng b(derive_seed(42, 1));
  EXPECT_NE(a.next_u64(), b.next_u64());
}

}  // namespace
}  // namespace mesen::random
