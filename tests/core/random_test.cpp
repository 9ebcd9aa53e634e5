#include "sim/core/random.h"

#include <gtest/gtest.h>

#include <cmath>

namespace millimap {
namespace {

TEST(Random, SameSeedAndStreamGiveSameSequence) {
  Random a(42, 7), b(42, 7), c(42, 8);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const uint64_t x = a.NextU64();
    EXPECT_EQ(x, b.NextU64());
    differs = differs || x != c.NextU64();
  }
  EXPECT_TRUE(differs);
}

TEST(Random, NormalHasRequestedMoments) {
  Random r(1);
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = r.Normal(2.0, 3.0);
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / n;
  const double var = sum2 / n - mean * mean;
  // Standard error of the mean: 3 / sqrt(n) = 0.0067;
  // of the variance about 9 * sqrt(2 / n) = 0.028.
  EXPECT_NEAR(mean, 2.0, 0.03);
  EXPECT_NEAR(var, 9.0, 0.15);
}

TEST(Random, UniformIntCoversInclusiveRange) {
  Random r(3);
  int seen[5] = {0};
  for (int i = 0; i < 1000; ++i) {
    const int v = r.UniformInt(-2, 2);
    ASSERT_GE(v, -2);
    ASSERT_LE(v, 2);
    ++seen[v + 2];
  }
  for (int s : seen) EXPECT_GT(s, 100);
}

}  // namespace
}  // namespace millimap
