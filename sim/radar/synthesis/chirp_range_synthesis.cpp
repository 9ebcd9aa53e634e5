#include "sim/radar/synthesis/chirp_range_synthesis.h"

#include <algorithm>
#include <cmath>

#include "sim/core/complex_product.h"
#include "sim/radar/synthesis/if_synthesis.h"
#include "sim/radar/synthesis/synthesis_planes.h"
#include "sim/radar/synthesis/window_tone_spectrum.h"

namespace millimap {

void AddPathChirpSpectra(const RadarConfig& config, const std::vector<RadarPath>& paths,
                         const std::vector<int>& channels, int loop, double tolerance,
                         std::vector<std::complex<float>>* spectra) {
  if (paths.empty()) return;
  const PathPhasorModel model(config);
  const int k_size = config.RangeFftSize();
  const WindowToneSpectrum& tone = WindowToneSpectrum::Shared(
      kRectangularWindow, config.profile.adc_samples, k_size, k_size / 2);
  std::complex<double> base[PathPhasorModel::kMaxChannels], loop_step;
  const int n = static_cast<int>(channels.size());
  // The sums, [bin][i] split, and one path's taps and coefficients.
  SynthesisPlanes& planes = SynthesisPlanes::ThreadLocal(size_t(k_size) * n);
  std::vector<float> taps(k_size), value_re(n), value_im(n);
  for (const RadarPath& path : paths) {
    const double cycles = model.ComputeChannels(path, base, &loop_step);
    // s^l of the chirp's loop; |s| = 1, so by its angle.
    const std::complex<double> loop_phase = std::polar(1.0, loop * std::arg(loop_step));
    const std::complex<double> coefficient = Times(loop_phase, tone.TonePhase(cycles));
    double amplitude = 0;
    for (int i = 0; i < n; ++i) {
      const std::complex<double> value = Times(base[channels[i]], coefficient);
      value_re[i] = static_cast<float>(value.real());
      value_im[i] = static_cast<float>(value.imag());
      amplitude = std::max(amplitude, std::abs(base[channels[i]]));
    }
    const int half_width = tone.HalfWidth(amplitude * tone.window_sum(), tolerance, k_size / 2);
    const int width = std::min(2 * half_width + 1, k_size);
    const int center = static_cast<int>(std::lround(cycles * k_size));
    const int first = width == k_size ? 0 : center - half_width;
    tone.Amplitudes(cycles, first, width, taps.data());
    for (int j = 0, bin = ((first % k_size) + k_size) % k_size; j < width; ++j) {
      planes.ScaleAdd(value_re.data(), value_im.data(), taps[j], n, size_t(bin) * n);
      if (++bin == k_size) bin = 0;
    }
  }
  // One multiply-add a bin and channel: the bin's factor of the linear phase times the sum.
  const std::vector<std::complex<float>>& phase = tone.BinPhases();
  for (int k = 0; k < k_size; ++k) {
    for (int i = 0; i < n; ++i) {
      const size_t at = size_t(k) * n + i;
      (*spectra)[size_t(i) * k_size + k] +=
          Times(std::complex<float>(planes.re[at], planes.im[at]), phase[k]);
    }
  }
}

}  // namespace millimap
