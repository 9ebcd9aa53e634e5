#include "sim/radar/detection/fft.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/core/random.h"

namespace millimap {
namespace {

TEST(Fft, EqualsTheDefinitionOfTheDft) {
  for (int n : {1, 2, 16, 64, 256}) {
    Random random(7, n);
    std::vector<std::complex<float>> x(n);
    for (auto& v : x) v = {float(random.Normal()), float(random.Normal())};
    std::vector<std::complex<float>> y = x;
    Fft(n).Forward(y.data());
    for (int k = 0; k < n; ++k) {
      std::complex<double> sum(0, 0);
      for (int i = 0; i < n; ++i)
        sum += std::complex<double>(x[i]) * std::polar(1.0, -2 * M_PI * k * i / n);
      EXPECT_NEAR(y[k].real(), sum.real(), 1e-4 * std::sqrt(n)) << "n " << n << " k " << k;
      EXPECT_NEAR(y[k].imag(), sum.imag(), 1e-4 * std::sqrt(n)) << "n " << n << " k " << k;
    }
  }
}

TEST(Fft, StridedTransformMatchesContiguous) {
  const int n = 16, stride = 5;
  std::vector<std::complex<float>> strided(n * stride), line(n), scratch;
  for (int i = 0; i < n; ++i) line[i] = strided[i * stride] = {float(i), float(-i * i)};
  const Fft fft(n);
  fft.Forward(line.data());
  fft.ForwardStrided(strided.data(), stride, &scratch);
  for (int i = 0; i < n; ++i) EXPECT_EQ(strided[i * stride], line[i]);
}

TEST(Fft, RejectsSizesThatAreNotPowersOfTwo) {
  EXPECT_THROW(Fft(240), std::invalid_argument);
}

}  // namespace
}  // namespace millimap
