#include "sim/radar/range_domain_synthesis.h"

#include <algorithm>
#include <cmath>
#include <complex>

#include "sim/radar/if_synthesis.h"

namespace millimap {
namespace {

using Complexd = std::complex<double>;

// G(x) = sum_{n<N} x^n for |x| = 1, given x^N.
Complexd GeometricSum(Complexd x, Complexd x_pow_n, int n) {
  const Complexd denominator = 1.0 - x;
  const double norm = std::norm(denominator);
  if (norm < 1e-18) return Complexd(n, 0);
  return (1.0 - x_pow_n) * std::conj(denominator) / norm;
}

// out += a * s over `count` complex values held as split planes; written out (no std::complex
// products, which call the NaN-checking __mulsc3) so that it vectorises.
void MultiplyAdd(const float* __restrict a_re, const float* __restrict a_im, float s_re,
                 float s_im, int count, float* __restrict out_re, float* __restrict out_im) {
  for (int i = 0; i < count; ++i) {
    out_re[i] += a_re[i] * s_re - a_im[i] * s_im;
    out_im[i] += a_re[i] * s_im + a_im[i] * s_re;
  }
}

}  // namespace

void AddPathRangeSpectra(const RadarConfig& config, const std::vector<RadarPath>& paths,
                         RangeDopplerCube* cube, int half_width_bins, double tolerance) {
  if (paths.empty()) return;
  const PathPhasorModel model(config);
  const int n = config.profile.adc_samples;
  const int k_size = cube->range_bins;
  const int loops = config.frame.loops;
  const int rows = model.rows();
  // Planes [bin][row], kept per thread so their pages are reused frame after frame.
  thread_local std::vector<float> plane_re, plane_im;
  plane_re.assign(size_t(k_size) * rows, 0.0f);
  plane_im.assign(size_t(k_size) * rows, 0.0f);
  std::vector<std::complex<float>> channel(rows);
  std::vector<float> channel_re(rows), channel_im(rows);
  double window_sum = 0;  // sum of the Hann weights: (N - 1) / 2
  for (int i = 0; i < n; ++i) window_sum += 0.5 * (1.0 - std::cos(2.0 * M_PI * i / (n - 1)));
  const double b = 2.0 * M_PI / (n - 1);
  const Complexd shift[3] = {1.0, std::polar(1.0, b), std::polar(1.0, -b)};
  const Complexd shift_pow_n[3] = {1.0, std::polar(1.0, std::fmod(b * n, 2.0 * M_PI)),
                                   std::polar(1.0, -std::fmod(b * n, 2.0 * M_PI))};
  const double weight[3] = {0.5, -0.25, -0.25};
  const Complexd step = std::polar(1.0, -2.0 * M_PI / k_size);           // W
  const Complexd step_pow_n = std::polar(1.0, -2.0 * M_PI * n / k_size);  // W^N
  for (size_t p = 0; p < paths.size(); ++p) {
    const double cycles = model.Compute(paths[p], channel.data());
    const int center = static_cast<int>(std::lround(cycles * k_size));
    int half_width = half_width_bins;
    if (tolerance > 0) {
      // Largest channel amplitude of this path times the peak of its spectrum.
      double amplitude = 0;
      for (int row = 0; row < rows; row += loops) {
        amplitude = std::max(amplitude, double(std::norm(channel[row])));
      }
      amplitude = std::sqrt(amplitude);
      const double k = std::cbrt(amplitude * window_sum * 2.0 / (M_PI * tolerance));
      half_width = std::clamp(static_cast<int>(std::ceil(k)), 2, half_width_bins);
    }
    for (int row = 0; row < rows; ++row) {
      channel_re[row] = channel[row].real();
      channel_im[row] = channel[row].imag();
    }
    const int width = std::min(2 * half_width + 1, k_size);
    const int first = width == k_size ? 0 : center - half_width;
    // x = z W^k e^{j s} for each of the three terms, advanced bin by bin by W (and x^N by W^N).
    Complexd x[3], x_pow_n[3];
    const double start = 2.0 * M_PI * (cycles - double(first) / k_size);
    const Complexd z = std::polar(1.0, start);
    const Complexd z_pow_n = std::polar(1.0, std::fmod(start * n, 2.0 * M_PI));
    for (int t = 0; t < 3; ++t) {
      x[t] = z * shift[t];
      x_pow_n[t] = z_pow_n * shift_pow_n[t];
    }
    for (int j = 0; j < width; ++j) {
      Complexd sum(0, 0);
      for (int t = 0; t < 3; ++t) {
        sum += weight[t] * GeometricSum(x[t], x_pow_n[t], n);
        x[t] *= step;
        x_pow_n[t] *= step_pow_n;
      }
      const int bin = ((first + j) % k_size + k_size) % k_size;
      MultiplyAdd(channel_re.data(), channel_im.data(), static_cast<float>(sum.real()),
                  static_cast<float>(sum.imag()), rows, &plane_re[size_t(bin) * rows],
                  &plane_im[size_t(bin) * rows]);
    }
  }
  for (int row = 0; row < rows; ++row) {
    const int v = row / loops, l = row % loops;
    std::complex<float>* out = &cube->at(v, l, 0);
    for (int k = 0; k < k_size; ++k) {
      out[k] += std::complex<float>(plane_re[size_t(k) * rows + row], plane_im[size_t(k) * rows + row]);
    }
  }
}

}  // namespace millimap
