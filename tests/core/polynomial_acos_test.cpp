#include "sim/core/polynomial_acos.h"

#include <gtest/gtest.h>

#include <cmath>

namespace millimap {
namespace {

TEST(PolynomialAcos, WithinTheStatedErrorOfAcosOverZeroToOne) {
  double worst = 0;
  for (int i = 0; i <= 100000; ++i) {
    const double x = i / 100000.0;
    worst = std::max(worst, std::abs(PolynomialAcos(x) - std::acos(x)));
  }
  // Abramowitz & Stegun 4.4.46 state 2e-8; the printed 10-digit a0 alone is 2.2e-8 off pi/2.
  EXPECT_LT(worst, 2.5e-8);
  EXPECT_GT(worst, 1e-10);  // it is the polynomial, not acos itself
  EXPECT_EQ(PolynomialAcos(1.0), 0.0);
  EXPECT_NEAR(PolynomialAcos(0.5), M_PI / 3, 2e-8);
}

}  // namespace
}  // namespace millimap
