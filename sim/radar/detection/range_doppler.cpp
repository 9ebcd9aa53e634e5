#include "sim/radar/detection/range_doppler.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace millimap {

RangeDopplerProcessor::RangeDopplerProcessor(const RadarConfig& config)
    : samples_(config.profile.adc_samples),
      loops_(config.frame.loops),
      range_fft_(config.RangeFftSize()),
      doppler_fft_(config.DopplerFftSize()),
      range_window_(WindowSamples(kRangeWindow, config.profile.adc_samples)),
      doppler_window_(WindowSamples(kDopplerWindow, config.frame.loops)) {}

RangeDopplerCube RangeDopplerProcessor::RangeFft(const AdcCube& adc) const {
  RangeDopplerCube cube;
  cube.channels = adc.channels;
  cube.doppler_bins = doppler_fft_.size();
  cube.range_bins = range_fft_.size();
  cube.data.assign(size_t(cube.channels) * cube.doppler_bins * cube.range_bins, {0.0f, 0.0f});
  for (int v = 0; v < adc.channels; ++v) {
    for (int l = 0; l < adc.chirps; ++l) {
      const std::complex<float>* in = &adc.at(v, l, 0);
      std::complex<float>* out = &cube.at(v, l, 0);
      for (int n = 0; n < samples_; ++n) out[n] = in[n] * range_window_[n];
      range_fft_.Forward(out);
    }
  }
  return cube;
}

void RangeDopplerProcessor::DopplerFft(RangeDopplerCube* cube) const {
  // Each channel's [Doppler][range] plane at once, row l the chirps' range spectra (zero beyond
  // the loops), windowed.
  if (cube->doppler_bins != doppler_fft_.size()) {
    throw std::invalid_argument("DopplerFft: the cube's Doppler bins are not the FFT's size");
  }
  const size_t row = size_t(cube->range_bins);
  for (int v = 0; v < cube->channels; ++v) {
    std::complex<float>* plane = &cube->at(v, 0, 0);
    for (int l = 0; l < cube->doppler_bins; ++l) {
      std::complex<float>* r = plane + l * row;
      if (l >= loops_) {
        std::fill(r, r + row, std::complex<float>(0, 0));
        continue;
      }
      const float w = doppler_window_[l];
      for (size_t k = 0; k < row; ++k) r[k] *= w;
    }
    doppler_fft_.ForwardColumns(plane, cube->range_bins);
  }
}

DetectionMatrix RangeDopplerProcessor::DetectionMatrixOf(const RangeDopplerCube& cube) const {
  DetectionMatrix m;
  m.doppler_bins = cube.doppler_bins;
  m.range_bins = cube.range_bins;
  const size_t cells = size_t(m.doppler_bins) * m.range_bins;
  m.log2_magnitude.assign(cells, 0.0f);
  int sum_size = 1;
  while (sum_size < cube.channels) sum_size <<= 1;
  // log2 |X| = 0.5 log2 |X|^2, times the HWA sum's 1 / 2^ceil(log2 V); a floor far below any
  // thermal noise keeps it finite on a noiseless cube.
  const float scale = 0.5f / static_cast<float>(sum_size);
  for (int v = 0; v < cube.channels; ++v) {
    const std::complex<float>* x = &cube.data[v * cells];
    float* d = m.log2_magnitude.data();
    for (size_t i = 0; i < cells; ++i) d[i] += scale * std::log2(std::max(std::norm(x[i]), 1e-38f));
  }
  return m;
}

std::vector<float> RangeDopplerProcessor::RangeProfile(const RangeDopplerCube& range_fft) const {
  std::vector<double> sum(range_fft.range_bins, 0.0);
  for (int v = 0; v < range_fft.channels; ++v) {
    for (int l = 0; l < loops_; ++l) {
      const std::complex<float>* x = &range_fft.at(v, l, 0);
      for (int k = 0; k < range_fft.range_bins; ++k) sum[k] += std::abs(x[k]);
    }
  }
  std::vector<float> profile(range_fft.range_bins);
  const double count = double(range_fft.channels) * loops_;
  for (int k = 0; k < range_fft.range_bins; ++k) profile[k] = static_cast<float>(sum[k] / count);
  return profile;
}

}  // namespace millimap
