#pragma once
// Seeded random numbers with bytes that do not depend on the standard library or the thread
// count: xoshiro256** (Blackman & Vigna, 2018) seeded by splitmix64, and Box-Muller normals.
// Parallel work derives one stream per item: Random(seed, item) is the same whichever thread
// draws it.

#include <cstdint>

namespace millimap {

class Random {
 public:
  explicit Random(uint64_t seed, uint64_t stream = 0);

  uint64_t NextU64();
  double Uniform();                      // in [0, 1)
  double Uniform(double lo, double hi);  // in [lo, hi)
  int UniformInt(int lo, int hi);        // in [lo, hi], inclusive
  double Normal(double mean = 0, double stddev = 1);
  bool Bernoulli(double p);

 private:
  uint64_t s_[4];
  double spare_normal_ = 0;
  bool has_spare_ = false;
};

// splitmix64 mixing step (Steele et al., 2014), also used to derive stream seeds.
uint64_t SplitMix64(uint64_t& state);

}  // namespace millimap
