#include "sim/radar/detection/range_azimuth_image.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "sim/core/error.h"
#include "sim/core/linspace_grid.h"
#include "sim/radar/synthesis/chirp_range_synthesis.h"

namespace millimap {

RangeAzimuthImager::RangeAzimuthImager(const RadarConfig& config)
    : config_(RequireValid(config)),
      range_fft_size_(config_.RangeFftSize()),
      range_fft_(range_fft_size_),
      azimuth_fft_(config_.range_azimuth_image.azimuth_fft_size) {
  const RangeAzimuthImageConfig& image = config_.range_azimuth_image;
  const std::vector<VirtualChannel> virtuals = VirtualChannels(config_);
  for (int tx : image.azimuth_tx) {
    for (size_t v = 0; v < virtuals.size(); ++v) {
      if (virtuals[v].tx == tx) channels_.push_back(static_cast<int>(v));
    }
  }
  std::stable_sort(channels_.begin(), channels_.end(), [&](int a, int b) {
    return virtuals[a].position_half_wavelengths.y() < virtuals[b].position_half_wavelengths.y();
  });
  if (static_cast<int>(channels_.size()) > image.azimuth_fft_size) {
    ThrowInputError("range_azimuth_image", "more azimuth channels than the azimuth FFT size");
  }
  row_grid_ = Linspace(0, image.max_range_m, image.rows);
  column_grid_ = Linspace(-image.image_azimuth_deg, image.image_azimuth_deg, image.columns);
}

double RangeAzimuthImager::RangeBinNoise() const {
  return std::sqrt(config_.NoisePowerW() * std::pow(10.0, config_.profile.rx_gain_db / 10.0) *
                   config_.profile.adc_samples);
}

std::vector<std::complex<float>> RangeAzimuthImager::ChirpSpectra(const AdcCube& adc) const {
  const int n = static_cast<int>(channels_.size());
  std::vector<std::complex<float>> spectra(size_t(n) * range_fft_size_, {0, 0});
  for (int i = 0; i < n; ++i) {
    std::complex<float>* row = &spectra[size_t(i) * range_fft_size_];
    const std::complex<float>* samples = &adc.at(channels_[i], config_.range_azimuth_image.loop, 0);
    std::copy(samples, samples + adc.samples, row);
    range_fft_.Forward(row);
  }
  return spectra;
}

RangeAzimuthMap RangeAzimuthImager::FromAdc(const AdcCube& adc) const {
  return AzimuthTransform(ChirpSpectra(adc));
}

RangeAzimuthMap RangeAzimuthImager::FromPaths(const std::vector<RadarPath>& paths,
                                              const AdcCube& noise, double tolerance) const {
  std::vector<std::complex<float>> spectra = ChirpSpectra(noise);
  AddPathChirpSpectra(config_, paths, channels_, config_.range_azimuth_image.loop, tolerance,
                      &spectra);
  return AzimuthTransform(spectra);
}

RangeAzimuthMap RangeAzimuthImager::AzimuthTransform(
    const std::vector<std::complex<float>>& spectra) const {
  const int n = static_cast<int>(channels_.size());
  const int m_size = azimuth_fft_.size();
  RangeAzimuthMap map;
  map.azimuth_bins = m_size;
  map.range_bins = range_fft_size_;
  map.magnitude.resize(size_t(m_size) * range_fft_size_);
  // The channels' spectra as the first rows of an [azimuth][range] plane, zero beyond them.
  std::vector<std::complex<float>> plane(size_t(m_size) * range_fft_size_, {0, 0});
  std::copy(spectra.begin(), spectra.begin() + size_t(n) * range_fft_size_, plane.begin());
  azimuth_fft_.ForwardColumns(plane.data(), range_fft_size_);
  for (int m = 0; m < m_size; ++m) {  // fftshift: row m holds FFT bin m - M/2
    const std::complex<float>* from = &plane[size_t((m + m_size / 2) % m_size) * range_fft_size_];
    float* to = &map.magnitude[size_t(m) * range_fft_size_];
    for (int k = 0; k < range_fft_size_; ++k) to[k] = std::abs(from[k]);
  }
  return map;
}

RadarImage RangeAzimuthImager::Image(const RangeAzimuthMap& map, double time_s) const {
  const RangeAzimuthImageConfig& c = config_.range_azimuth_image;
  RadarImage image{time_s, c.rows, c.columns, std::vector<uint8_t>(size_t(c.rows) * c.columns, 0)};
  const int first = std::min(c.skipped_bins, map.range_bins);
  float largest = 0;
  for (int m = 0; m < map.azimuth_bins; ++m) {
    for (int k = first; k < map.range_bins; ++k) largest = std::max(largest, map.at(m, k));
  }
  if (!(largest > 0)) return image;
  struct Point {
    int row, column;
    double intensity;  // dB
  };
  std::vector<Point> points;
  const double bin = config_.RangeBinSize();
  const float threshold = static_cast<float>(c.magnitude_threshold) * largest;
  for (int m = 0; m < map.azimuth_bins; ++m) {
    const double s = 1.0 - 2.0 * m / (map.azimuth_bins - 1);
    const double azimuth_deg = std::asin(s) * 180.0 / M_PI;
    if (!(std::abs(azimuth_deg) <= c.max_azimuth_deg)) continue;
    const int column = FirstAtOrAbove(column_grid_, azimuth_deg);
    for (int k = first; k < map.range_bins; ++k) {
      const float value = map.at(m, k);
      if (!(value >= threshold)) continue;
      const double r = k * bin;
      const double x = r * std::sqrt(1.0 - s * s), y = r * s;
      if (!(x > 0 && x <= c.max_x_m && std::abs(y) <= c.max_y_m && r > 0 && r <= c.max_range_m)) {
        continue;
      }
      points.push_back({FirstAtOrAbove(row_grid_, r), column, 10.0 * std::log10(value)});
    }
  }
  if (points.empty()) return image;
  double low = points[0].intensity, high = low;
  for (const Point& p : points) {
    low = std::min(low, p.intensity);
    high = std::max(high, p.intensity);
  }
  if (!(high > low)) return image;  // one level only: RadarHD's 0 / 0 leaves the image empty
  for (const Point& p : points) {
    const double v = (p.intensity - low) / (high - low);
    uint8_t& pixel = image.pixels[size_t(p.row) * c.columns + p.column];
    pixel = std::max(pixel, static_cast<uint8_t>(std::floor(255.0 * v)));
  }
  return image;
}

}  // namespace millimap
