#pragma once
// Range and Doppler processing of one frame, as in TI's mmWave demo for the xWR14xx (SDK 1.x,
// data_path.c and config_hwa_util.c): a windowed range FFT per chirp (zero-padded to the next
// power of two), a windowed Doppler FFT per range bin over the loops, then the detection matrix.
//
// Windows (MmwDemo_dataPathConfigCommon): Blackman on the range FFT (first sidelobe -58 dB, SNR
// loss (sum w)^2 / (N sum w^2) = 0.58 = -2.4 dB) and Hann on the Doppler FFT (-31 dB, 0.667 =
// -1.76 dB), cosine_window.h; WindowSnrGain gives the losses.
// Detection matrix: the HWA takes log2 |X_v| of every channel and sums the channels with an FFT of
// 2^ceil(log2 V) points whose every butterfly stage halves (config_hwa_util.c: "sum of
// magnitudes", butterflyScaling all stages), keeping bin 0:
//   D[d][k] = 2^-ceil(log2 V) sum_v log2 |X_v[d][k]|,
// the mean log2 magnitude for the 8 channels of the AWR1443BOOST (integration in the log domain).
// TI holds it in Q9; we keep floats, so a TI threshold T is T / 512 here, which TI's visualizer
// converts from dB as T = 512 dB / 6 for the xWR14xx (no factor of the channel count).

#include <complex>
#include <vector>

#include "sim/radar/config/radar_config.h"
#include "sim/radar/detection/cosine_window.h"
#include "sim/radar/detection/fft.h"
#include "sim/radar/synthesis/if_synthesis.h"

namespace millimap {

// The windows of TI's xWR14xx demo: MMW_WIN_BLACKMAN on the range FFT, MMW_WIN_HANNING on the
// Doppler FFT. The syntheses that add paths after the FFTs use the same.
constexpr CosineWindow kRangeWindow = kBlackmanWindow;
constexpr CosineWindow kDopplerWindow = kHannWindow;

// Complex range-Doppler spectra, [virtual channel][Doppler bin][range bin]; Doppler bin d stands
// for the frequency d / (D T_loop), wrapped to [-D/2, D/2).
struct RangeDopplerCube {
  int channels = 0;
  int doppler_bins = 0;
  int range_bins = 0;
  std::vector<std::complex<float>> data;

  std::complex<float>& at(int v, int d, int k) {
    return data[(size_t(v) * doppler_bins + d) * range_bins + k];
  }
  const std::complex<float>& at(int v, int d, int k) const {
    return data[(size_t(v) * doppler_bins + d) * range_bins + k];
  }
};

// D[d][k] as above, row-major [Doppler][range].
struct DetectionMatrix {
  int doppler_bins = 0;
  int range_bins = 0;
  std::vector<float> log2_magnitude;
  float at(int d, int k) const { return log2_magnitude[size_t(d) * range_bins + k]; }
};

class RangeDopplerProcessor {
 public:
  explicit RangeDopplerProcessor(const RadarConfig& config);

  // Range FFTs of every chirp of every channel: the cube with doppler_bins = the Doppler FFT's
  // size (not yet Doppler-transformed; rows beyond the loops are zero when it is larger).
  RangeDopplerCube RangeFft(const AdcCube& adc) const;
  // Doppler FFTs in place over the loops of `cube` (from RangeFft; std::invalid_argument for a
  // cube of another Doppler size).
  void DopplerFft(RangeDopplerCube* cube) const;
  // The detection matrix D above, log2 units.
  DetectionMatrix DetectionMatrixOf(const RangeDopplerCube& cube) const;

  // Range profile of a frame: |range FFT| averaged over channels and chirps, float32, one value
  // per range bin (sqrt(W) at the ADC, times the window's coherent gain sum w).
  std::vector<float> RangeProfile(const RangeDopplerCube& range_fft) const;

  const std::vector<float>& range_window() const { return range_window_; }
  const std::vector<float>& doppler_window() const { return doppler_window_; }

 private:
  int samples_;
  int loops_;
  Fft range_fft_;
  Fft doppler_fft_;
  std::vector<float> range_window_;
  std::vector<float> doppler_window_;
};

}  // namespace millimap
