#include "sim/radar/synthesis/window_tone_spectrum.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <tuple>
#include <vector>

#include "sim/radar/detection/cosine_window.h"
#include "sim/radar/detection/range_doppler.h"
#include "sim/radar/synthesis/chirp_range_synthesis.h"

namespace millimap {
namespace {

// sum_{n<N} w_n e^{j 2 pi (c - k / K) n}, the definition.
std::complex<double> DirectSum(const std::vector<float>& w, double cycles, int k, int bins) {
  std::complex<double> sum(0, 0);
  for (size_t n = 0; n < w.size(); ++n) {
    sum += double(w[n]) * std::polar(1.0, 2 * M_PI * (cycles - double(k) / bins) * n);
  }
  return sum;
}

TEST(CosineWindow, TheDemoWindowsByHand) {
  // TI's MmwDemo_genWindow with phi = 2 pi / (N - 1): Blackman 0.42 - 0.5 cos + 0.08 cos 2.
  const std::vector<float> blackman = WindowSamples(kBlackmanWindow, 5);
  const double expected[5] = {0.0, 0.34, 1.0, 0.34, 0.0};  // cos(pi / 2) = 0, cos(pi) = -1
  for (int n = 0; n < 5; ++n) EXPECT_NEAR(blackman[n], expected[n], 1e-7) << n;
  const std::vector<float> hann = WindowSamples(kHannWindow, 16);
  EXPECT_NEAR(hann[0], 0.0, 1e-7);
  EXPECT_NEAR(hann[5], 0.5 * (1 - std::cos(2 * M_PI * 5 / 15)), 1e-7);
  EXPECT_FLOAT_EQ(hann[3], hann[12]);  // symmetric
  // The SNR losses: Blackman sum = 0.42 (N - 1), sum w^2 = (0.42^2 + 0.5^2 / 2 + 0.08^2 / 2)
  // (N - 1) over whole periods, so (sum w)^2 / (N sum w^2) -> 0.42^2 / 0.3046 = 0.579 for large N.
  EXPECT_NEAR(WindowSnrGain(WindowSamples(kBlackmanWindow, 4001)), 0.1764 / 0.3046, 1e-3);
  EXPECT_NEAR(WindowSnrGain(HannWindow(4001)), 0.25 / 0.375, 1e-3);
  // The demo's choice: Blackman in range, Hann in Doppler.
  EXPECT_EQ(kRangeWindow.a2, kBlackmanWindow.a2);
  EXPECT_EQ(kDopplerWindow.a2, 0.0);
}

// The range FFT's (240 samples in 256 bins, Blackman) and the Doppler FFT's (16 loops in 16
// bins, Hann) spectra, tabulated bins and bins beyond the table alike, against the direct sum.
TEST(WindowToneSpectrum, EqualsTheDirectSum) {
  for (const auto& [window, samples, bins, reach] :
       {std::tuple{kBlackmanWindow, 240, 256, 6}, std::tuple{kHannWindow, 16, 16, 8},
        std::tuple{kHannWindow, 240, 256, 6}}) {
    const WindowToneSpectrum spectrum(window, samples, bins, reach);
    const std::vector<float> w = WindowSamples(window, samples);
    double sum = 0;
    for (float x : w) sum += x;
    EXPECT_NEAR(spectrum.window_sum(), sum, 1e-9);
    for (double cycles : {0.0, 0.1234, 0.5, -0.377, 0.9871}) {
      const int center = static_cast<int>(std::lround(cycles * bins));
      const int first = center - reach - 3, count = 2 * reach + 7;  // 3 bins past the table
      std::vector<std::complex<double>> out(count);
      spectrum.Evaluate(cycles, first, count, out.data());
      for (int j = 0; j < count; ++j) {
        const std::complex<double> direct = DirectSum(w, cycles, first + j, bins);
        EXPECT_LT(std::abs(out[j] - direct), 2e-5 * spectrum.window_sum())
            << samples << " samples, cycles " << cycles << ", bin " << first + j;
        EXPECT_LT(std::abs(spectrum.ClosedForm(cycles - double(first + j) / bins) - direct),
                  2e-6 * spectrum.window_sum());  // the window held in float
        const double offset = cycles * bins - (first + j);
        EXPECT_NEAR(spectrum.Amplitude(offset), std::abs(direct), 2e-5 * spectrum.window_sum());
      }
    }
  }
}

// The synthesis passes' split: the tone's phase, the bin's phase and the real taps, with the sign
// where the bins wrap, give the direct sum at every wrapped bin. Windows of an even and an odd
// number of samples (the sign flips per wrap only for even N), taps that run across 0 and K,
// on both sides of the table.
TEST(WindowToneSpectrum, TonePhaseBinPhaseAndAmplitudesGiveTheDirectSum) {
  for (const auto& [window, samples, bins, reach] :
       {std::tuple{kBlackmanWindow, 240, 256, 6}, std::tuple{kHannWindow, 15, 16, 8},
        std::tuple{kRectangularWindow, 64, 128, 64}}) {
    const WindowToneSpectrum spectrum(window, samples, bins, reach);
    const std::vector<float> w = WindowSamples(window, samples);
    for (double cycles : {0.0123, 0.4987, -0.377, 0.9871, 1.61}) {
      const int center = static_cast<int>(std::lround(cycles * bins));
      const int first = center - bins, count = 2 * bins;  // two periods, wrapped
      std::vector<float> taps(count);
      spectrum.Amplitudes(cycles, first, count, taps.data());
      WrapSigns signs(samples, bins, first);
      for (int j = 0; j < count; ++j) {
        const int bin = first + j, k = ((bin % bins) + bins) % bins;
        const std::complex<double> split = spectrum.TonePhase(cycles) *
                                           std::complex<double>(spectrum.BinPhases()[k]) *
                                           double(taps[j]);
        EXPECT_LT(std::abs(split - DirectSum(w, cycles, k, bins)), 2e-5 * spectrum.window_sum())
            << samples << " samples, cycles " << cycles << ", bin " << bin;
        EXPECT_EQ(signs.Next(), LinearPhaseWrapSign(samples, bins, bin)) << bin;
      }
    }
  }
  EXPECT_EQ(LinearPhaseWrapSign(240, 256, -1), -1.0f);
  EXPECT_EQ(LinearPhaseWrapSign(240, 256, 256), -1.0f);
  EXPECT_EQ(LinearPhaseWrapSign(240, 256, 511), -1.0f);
  EXPECT_EQ(LinearPhaseWrapSign(240, 256, -257), 1.0f);
  EXPECT_EQ(LinearPhaseWrapSign(15, 16, -1), 1.0f);
}

// The half width leaves out only bins below the tolerance, and is the smallest that does: checked
// against the direct sum over the whole period, for tones between bins.
TEST(WindowToneSpectrum, HalfWidthLeavesOutOnlyBinsUnderTheTolerance) {
  const WindowToneSpectrum spectrum(kBlackmanWindow, 240, 256, 24);
  const std::vector<float> w = WindowSamples(kBlackmanWindow, 240);
  // The Blackman main lobe reaches 3 x 256 / 240 = 3.2 bins; its sidelobes are 58 dB down and
  // fall by 18 dB an octave (Harris 1978).
  EXPECT_GT(spectrum.RelativeEnvelope(2), 1e-2);
  EXPECT_LT(spectrum.RelativeEnvelope(4), 1.3e-3);
  EXPECT_LT(spectrum.RelativeEnvelope(10), 2e-4);
  for (double peak : {10.0, 1e3, 1e4}) {
    const int h = spectrum.HalfWidth(peak, 1.0, 24);
    ASSERT_LT(h, 24);  // under the cap, so the bound holds
    double left_out = 0;
    for (double cycles : {0.1, 0.1 + 0.5 / 256, 0.1 + 0.27 / 256}) {
      const int center = static_cast<int>(std::lround(cycles * 256));
      for (int k = 0; k < 256; ++k) {
        const int offset = ((k - center) % 256 + 256 + 128) % 256 - 128;
        if (std::abs(offset) <= h) continue;
        left_out = std::max(left_out,
                            peak * std::abs(DirectSum(w, cycles, k, 256)) / spectrum.window_sum());
      }
    }
    EXPECT_LE(left_out, 1.0) << "peak " << peak << ", h " << h;
    if (h > 2 && h < 24) {
      EXPECT_GT(peak * spectrum.RelativeEnvelope(h - 1), 1.0) << "peak " << peak << ", h " << h;
    }
  }
  EXPECT_EQ(spectrum.HalfWidth(1e-3, 1, 24), 2);   // never under 2
  EXPECT_EQ(spectrum.HalfWidth(1e12, 1, 24), 24);  // never over the cap
  EXPECT_EQ(spectrum.HalfWidth(1000, 0, 24), 24);  // no tolerance: the cap
}

}  // namespace
}  // namespace millimap
