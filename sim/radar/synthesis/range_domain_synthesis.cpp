#include "sim/radar/synthesis/range_domain_synthesis.h"

#include <algorithm>
#include <cmath>
#include <complex>

#include "sim/radar/synthesis/if_synthesis.h"
#include "sim/radar/synthesis/synthesis_planes.h"
#include "sim/radar/synthesis/window_tone_spectrum.h"

namespace millimap {

void AddPathRangeSpectra(const RadarConfig& config, const std::vector<RadarPath>& paths,
                         RangeDopplerCube* cube, int half_width_bins, double tolerance) {
  if (paths.empty()) return;
  const PathPhasorModel model(config);
  const int k_size = cube->range_bins;
  const int loops = config.frame.loops;
  const int rows = model.rows();
  const WindowToneSpectrum& range =
      WindowToneSpectrum::Shared(kRangeWindow, config.profile.adc_samples, k_size, half_width_bins);
  // Planes [bin][row].
  SynthesisPlanes& planes = SynthesisPlanes::ThreadLocal(size_t(k_size) * rows);
  std::vector<std::complex<float>> channel(rows);
  std::vector<float> channel_re(rows), channel_im(rows);
  std::vector<std::complex<double>> spectrum(k_size);
  for (size_t p = 0; p < paths.size(); ++p) {
    const double cycles = model.Compute(paths[p], channel.data());
    const int center = static_cast<int>(std::lround(cycles * k_size));
    // Largest channel amplitude of this path times the peak of its spectrum.
    double amplitude = 0;
    for (int row = 0; row < rows; row += loops) {
      amplitude = std::max(amplitude, double(std::norm(channel[row])));
    }
    const int half_width =
        range.HalfWidth(std::sqrt(amplitude) * range.window_sum(), tolerance, half_width_bins);
    for (int row = 0; row < rows; ++row) {
      channel_re[row] = channel[row].real();
      channel_im[row] = channel[row].imag();
    }
    const int width = std::min(2 * half_width + 1, k_size);
    const int first = width == k_size ? 0 : center - half_width;
    range.Evaluate(cycles, first, width, spectrum.data());
    for (int j = 0; j < width; ++j) {
      const int bin = ((first + j) % k_size + k_size) % k_size;
      planes.MultiplyAdd(channel_re.data(), channel_im.data(), std::complex<float>(spectrum[j]),
                         rows, size_t(bin) * rows);
    }
  }
  for (int row = 0; row < rows; ++row) {
    const int v = row / loops, l = row % loops;
    std::complex<float>* out = &cube->at(v, l, 0);
    for (int k = 0; k < k_size; ++k) {
      out[k] +=
          std::complex<float>(planes.re[size_t(k) * rows + row], planes.im[size_t(k) * rows + row]);
    }
  }
}

}  // namespace millimap
