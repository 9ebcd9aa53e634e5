#include "sim/radar/synthesis/range_doppler_synthesis.h"

#include <algorithm>
#include <cmath>
#include <complex>

#include "sim/core/complex_product.h"
#include "sim/radar/synthesis/if_synthesis.h"
#include "sim/radar/synthesis/synthesis_planes.h"
#include "sim/radar/synthesis/window_tone_spectrum.h"

namespace millimap {

void AddPathRangeDopplerSpectra(const RadarConfig& config, const std::vector<RadarPath>& paths,
                                RangeDopplerCube* cube, double tolerance,
                                const LayeredSynthesis& layered, int max_range_half_width) {
  if (paths.empty()) return;
  const PathPhasorModel model(config);
  const int num_k = cube->range_bins, num_d = cube->doppler_bins;
  const int num_v = static_cast<int>(model.channels().size());
  const WindowToneSpectrum& range = WindowToneSpectrum::Shared(
      kRangeWindow, config.profile.adc_samples, num_k, max_range_half_width);
  const WindowToneSpectrum& doppler =
      WindowToneSpectrum::Shared(kDopplerWindow, config.frame.loops, num_d, num_d / 2);
  const double peak_gain = range.window_sum() * doppler.window_sum();
  SynthesisPlanes& planes = SynthesisPlanes::ThreadLocal(size_t(num_k) * num_d * num_v);
  std::complex<double> base[PathPhasorModel::kMaxChannels], loop_step;
  const int spectral_width = LayeredRangeSpectra::kBinsBelow + LayeredRangeSpectra::kBinsAbove + 1;
  // A path's taps without the windows' linear phase: its range bins' (real amplitudes, or a
  // layered construction's complex spectrum) and its Doppler bins' (real amplitudes). The bins'
  // factors of the phase (WindowToneSpectrum::BinPhases) multiply the Doppler taps at once and
  // each range tap as it is added.
  std::vector<float> amplitudes(std::max({num_k, num_d, spectral_width}));
  std::vector<std::complex<float>> range_taps(std::max(num_k, spectral_width)), doppler_taps(num_d);
  const std::vector<std::complex<float>>& range_phase = range.BinPhases();
  const std::vector<std::complex<float>>& doppler_phase = doppler.BinPhases();
  // base_v e^{j pi (N - 1) c} e^{j pi (L - 1) c_d} times the Doppler taps, [d][v] from the
  // window's first bin, split.
  std::vector<float> bq_re(size_t(num_d) * num_v), bq_im(size_t(num_d) * num_v);
  for (const RadarPath& path : paths) {
    const double sample_cycles = model.ComputeChannels(path, base, &loop_step);
    const double loop_cycles = std::arg(loop_step) / (2.0 * M_PI);
    // Bins left out lie below the tolerance: each dimension's envelope beyond its half width
    // times the path's peak (the other dimension's response is at most its peak).
    const double peak = std::abs(base[0]) * peak_gain;
    const int h_d = doppler.HalfWidth(peak, tolerance, num_d);
    int width_k, first_k;
    const int center_k = static_cast<int>(std::lround(sample_cycles * num_k));
    if (layered.spectra != nullptr && peak >= layered.spectral_floor &&
        layered.spectra->Applies(path.last_reflection)) {
      // The construction's spectrum over its tabulated bins, trimmed at both ends to the
      // bins above the tolerance: first to those the tables' envelope says may reach it, then
      // by the values. When none does, the trim keeps the last tabulated bin.
      const double scale = peak / range.window_sum();
      const PathReflection& reflection = path.last_reflection;
      first_k = center_k - LayeredRangeSpectra::kBinsBelow;
      width_k = spectral_width;
      layered.spectra->NarrowToBinsAbove(reflection, sample_cycles, tolerance / scale, &first_k,
                                         &width_k);
      std::complex<float>* taps = range_taps.data();
      if (width_k > 0) {
        layered.spectra->Taps(reflection, sample_cycles, first_k, width_k, taps);
        int lo = 0, hi = width_k - 1;
        while (lo < hi && std::abs(taps[lo]) * scale < tolerance) ++lo;
        while (hi > lo && std::abs(taps[hi]) * scale < tolerance) --hi;
        std::copy(taps + lo, taps + hi + 1, taps);
        first_k += lo;
        width_k = hi - lo + 1;
      }
      if (width_k == 0 || (width_k == 1 && std::abs(taps[0]) * scale < tolerance)) {
        first_k = center_k - LayeredRangeSpectra::kBinsBelow + spectral_width - 1;
        width_k = 1;
        layered.spectra->Taps(reflection, sample_cycles, first_k, width_k, taps);
      }
    } else {
      const int h_k = range.HalfWidth(peak, tolerance, max_range_half_width);
      width_k = std::min(2 * h_k + 1, num_k);
      first_k = width_k == num_k ? 0 : center_k - width_k / 2;
      range.Amplitudes(sample_cycles, first_k, width_k, amplitudes.data());
      for (int i = 0; i < width_k; ++i) range_taps[i] = amplitudes[i];
    }
    const int width_d = std::min(2 * h_d + 1, num_d);
    // Centred on the peak even when it spans all D bins (wrapped), so every offset is tabulated.
    const int first_d = static_cast<int>(std::lround(loop_cycles * num_d)) - width_d / 2;
    doppler.Amplitudes(loop_cycles, first_d, width_d, amplitudes.data());
    const int d0 = ((first_d % num_d) + num_d) % num_d;
    for (int j = 0, d = d0; j < width_d; ++j) {
      doppler_taps[j] = amplitudes[j] * doppler_phase[d];
      if (++d == num_d) d = 0;
    }
    const std::complex<double> tone =
        range.TonePhase(sample_cycles) * doppler.TonePhase(loop_cycles);
    std::complex<float> coefficient[PathPhasorModel::kMaxChannels];
    for (int v = 0; v < num_v; ++v) coefficient[v] = std::complex<float>(Times(base[v], tone));
    for (int j = 0; j < width_d; ++j) {
      for (int v = 0; v < num_v; ++v) {
        const std::complex<float> value = Times(coefficient[v], doppler_taps[j]);
        bq_re[size_t(j) * num_v + v] = value.real();
        bq_im[size_t(j) * num_v + v] = value.imag();
      }
    }
    // The Doppler window as at most two runs of bins, split where it wraps.
    const int run1 = std::min(width_d, num_d - d0), run2 = width_d - run1;
    for (int i = 0, k = ((first_k % num_k) + num_k) % num_k; i < width_k; ++i) {
      const size_t row = size_t(k) * num_d;
      const std::complex<float> tap = Times(range_taps[i], range_phase[k]);
      if (++k == num_k) k = 0;
      planes.MultiplyAdd(bq_re.data(), bq_im.data(), tap, run1 * num_v, (row + d0) * num_v);
      if (run2 > 0) {
        planes.MultiplyAdd(&bq_re[size_t(run1) * num_v], &bq_im[size_t(run1) * num_v], tap,
                           run2 * num_v, row * num_v);
      }
    }
  }
  for (int k = 0; k < num_k; ++k) {
    for (int d = 0; d < num_d; ++d) {
      const size_t at = (size_t(k) * num_d + d) * num_v;
      for (int v = 0; v < num_v; ++v) {
        cube->at(v, d, k) += std::complex<float>(planes.re[at + v], planes.im[at + v]);
      }
    }
  }
}

}  // namespace millimap
