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

TEST(Fft, ColumnsEqualEachSequenceTransformedAlone) {
  for (int n : {1, 2, 16, 64}) {
    const int columns = 7;
    Random random(11, n);
    std::vector<std::complex<float>> rows(size_t(n) * columns);
    for (auto& v : rows) v = {float(random.Normal()), float(random.Normal())};
    std::vector<std::complex<float>> transformed = rows;
    const Fft fft(n);
    fft.ForwardColumns(transformed.data(), columns);
    for (int c = 0; c < columns; ++c) {
      std::vector<std::complex<float>> line(n);
      for (int i = 0; i < n; ++i) line[i] = rows[size_t(i) * columns + c];
      fft.Forward(line.data());
      for (int i = 0; i < n; ++i) {
        EXPECT_EQ(transformed[size_t(i) * columns + c], line[i]) << "n " << n << " column " << c;
      }
    }
  }
}

TEST(Fft, RejectsSizesThatAreNotPowersOfTwo) {
  EXPECT_THROW(Fft(240), std::invalid_argument);
}

}  // namespace
}  // namespace millimap
