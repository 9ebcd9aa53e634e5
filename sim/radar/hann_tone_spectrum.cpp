#include "sim/radar/hann_tone_spectrum.h"

#include <algorithm>
#include <cmath>

namespace millimap {
namespace {

using Complexd = std::complex<double>;

constexpr double kWeight[3] = {0.5, -0.25, -0.25};

// G(x) = sum_{n<N} x^n for |x| = 1, given x^N.
Complexd GeometricSum(Complexd x, Complexd x_pow_n, int n) {
  const Complexd denominator = 1.0 - x;
  const double norm = std::norm(denominator);
  if (norm < 1e-18) return Complexd(n, 0);
  return (1.0 - x_pow_n) * std::conj(denominator) / norm;
}

}  // namespace

HannToneSpectrum::HannToneSpectrum(int samples, int bins) : samples_(samples), bins_(bins) {
  for (int i = 0; i < samples; ++i) window_sum_ += 0.5 * (1.0 - std::cos(2.0 * M_PI * i / (samples - 1)));
  const double b = 2.0 * M_PI / (samples - 1);
  shift_[0] = 1.0;
  shift_[1] = std::polar(1.0, b);
  shift_[2] = std::polar(1.0, -b);
  shift_pow_n_[0] = 1.0;
  shift_pow_n_[1] = std::polar(1.0, std::fmod(b * samples, 2.0 * M_PI));
  shift_pow_n_[2] = std::polar(1.0, -std::fmod(b * samples, 2.0 * M_PI));
  step_ = std::polar(1.0, -2.0 * M_PI / bins);
  step_pow_n_ = std::polar(1.0, -2.0 * M_PI * samples / bins);
}

void HannToneSpectrum::Evaluate(double cycles, int first, int count, Complexd* out) const {
  // x = z W^k e^{j s} for each of the three terms, advanced bin by bin by W (and x^N by W^N).
  const double start = 2.0 * M_PI * (cycles - double(first) / bins_);
  const Complexd z = std::polar(1.0, start);
  const Complexd z_pow_n = std::polar(1.0, std::fmod(start * samples_, 2.0 * M_PI));
  Complexd x[3], x_pow_n[3];
  for (int t = 0; t < 3; ++t) {
    x[t] = z * shift_[t];
    x_pow_n[t] = z_pow_n * shift_pow_n_[t];
  }
  for (int j = 0; j < count; ++j) {
    Complexd sum(0, 0);
    for (int t = 0; t < 3; ++t) {
      sum += kWeight[t] * GeometricSum(x[t], x_pow_n[t], samples_);
      x[t] *= step_;
      x_pow_n[t] *= step_pow_n_;
    }
    out[j] = sum;
  }
}

int HannToneSpectrum::HalfWidth(double peak, double tolerance, int max_half_width) {
  if (!(tolerance > 0)) return max_half_width;
  const double h = std::cbrt(peak * 2.0 / (M_PI * tolerance));
  return std::clamp(static_cast<int>(std::ceil(h)), 2, max_half_width);
}

}  // namespace millimap
