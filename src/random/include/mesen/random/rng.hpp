// A small seeded random source with our own samplers: the standard library's distributions
// differ between implementations, and long simulations and golden runs must repeat exactly.
#pragma once

#include <cstdint>

namespace mesen::random {

// xoshiro256** (Blackman & Vigna), seeded through splitmix64.
class Rng {
 public:
  explicit Rng(std::uint64_t seed);

  std::uint64_t next_u64();
  double uniform01();                       // [0, 1)
  double uniform(double low, double high);  // [low, high)
  double normal(double mean, double sigma);
  double gamma(double shape, double scale);  // Marsaglia & Tsang 2000
  bool chance(double probability) { return uniform01() < probability; }

 private:
  std::uint64_t state_[4];
};

// A seed for a part of a system (seat k, component c) derived from one show seed.
std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t part);

}  // namespace mesen::random
