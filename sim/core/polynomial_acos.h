#pragma once
// arccos of x in [0, 1] without a libm call: Abramowitz & Stegun, Handbook of Mathematical
// Functions (1964), eq. 4.4.46,
//   acos(x) = sqrt(1 - x) (a0 + a1 x + ... + a7 x^7) + e(x),  |e(x)| <= 2e-8 rad.
// The radar tracer needs the incidence angle of every hit; its tables step 1.5e-3 rad.

#include <cmath>

namespace millimap {

inline double PolynomialAcos(double x) {
  constexpr double a[8] = {1.5707963050, -0.2145988016, 0.0889789874, -0.0501743046,
                           0.0308918810, -0.0170881256, 0.0066700901, -0.0012624911};
  double p = a[7];
  for (int i = 6; i >= 0; --i) p = p * x + a[i];
  return std::sqrt(1 - x) * p;
}

}  // namespace millimap
