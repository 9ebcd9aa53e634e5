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

}  // namespace

void AddPathRangeSpectra(const RadarConfig& config, const std::vector<RadarPath>& paths,
                         RangeDopplerCube* cube, int half_width_bins, double tolerance) {
  if (paths.empty()) return;
  const std::vector<VirtualChannel> channels = VirtualChannels(config);
  const int n = config.profile.adc_samples;
  const int k_size = cube->range_bins;
  const int loops = config.frame.loops;
  const int rows = static_cast<int>(channels.size()) * loops;
  std::vector<std::complex<float>> channel(rows);
  const int max_width = std::min(2 * half_width_bins + 1, k_size);
  double window_sum = 0;  // sum of the Hann weights: (N - 1) / 2
  for (int i = 0; i < n; ++i) window_sum += 0.5 * (1.0 - std::cos(2.0 * M_PI * i / (n - 1)));
  const double b = 2.0 * M_PI / (n - 1);
  const Complexd shift[3] = {1.0, std::polar(1.0, b), std::polar(1.0, -b)};
  const double weight[3] = {0.5, -0.25, -0.25};
  const Complexd step = std::polar(1.0, -2.0 * M_PI / k_size);           // W
  const Complexd step_pow_n = std::polar(1.0, -2.0 * M_PI * n / k_size);  // W^N
  std::vector<std::complex<float>> spectrum(max_width);
  std::vector<int> bins(max_width);
  for (size_t p = 0; p < paths.size(); ++p) {
    const double cycles = ComputePathPhasor(config, channels, paths[p], channel.data());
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
    const int width = std::min(2 * half_width + 1, k_size);
    const int first = width == k_size ? 0 : center - half_width;
    // x = z W^k e^{j s} for each of the three terms, advanced bin by bin by W (and x^N by W^N).
    Complexd x[3], x_pow_n[3];
    const double start = 2.0 * M_PI * (cycles - double(first) / k_size);
    for (int t = 0; t < 3; ++t) {
      const double angle = start + std::arg(shift[t]);
      x[t] = std::polar(1.0, angle);
      x_pow_n[t] = std::polar(1.0, std::fmod(angle * n, 2.0 * M_PI));
    }
    for (int j = 0; j < width; ++j) {
      Complexd sum(0, 0);
      for (int t = 0; t < 3; ++t) {
        sum += weight[t] * GeometricSum(x[t], x_pow_n[t], n);
        x[t] *= step;
        x_pow_n[t] *= step_pow_n;
      }
      spectrum[j] = std::complex<float>(sum);
      bins[j] = ((first + j) % k_size + k_size) % k_size;
    }
    const bool contiguous = bins[0] + width <= k_size && bins[width - 1] == bins[0] + width - 1;
    const float* sp = reinterpret_cast<const float*>(spectrum.data());
    for (int row = 0; row < rows; ++row) {
      const float cr = channel[row].real(), ci = channel[row].imag();
      const int v = row / loops, l = row % loops;
      float* out = reinterpret_cast<float*>(&cube->at(v, l, 0));
      // Written out: std::complex<float> products call the NaN-checking __mulsc3.
      if (contiguous) {
        float* o = out + 2 * bins[0];
        for (int j = 0; j < width; ++j) {
          const float sr = sp[2 * j], si = sp[2 * j + 1];
          o[2 * j] += cr * sr - ci * si;
          o[2 * j + 1] += cr * si + ci * sr;
        }
      } else {
        for (int j = 0; j < width; ++j) {
          const float sr = sp[2 * j], si = sp[2 * j + 1];
          out[2 * bins[j]] += cr * sr - ci * si;
          out[2 * bins[j] + 1] += cr * si + ci * sr;
        }
      }
    }
  }
}

}  // namespace millimap
