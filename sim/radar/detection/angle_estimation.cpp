#include "sim/radar/detection/angle_estimation.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace millimap {

AngleEstimator::AngleEstimator(const RadarConfig& config)
    : channels_(VirtualChannels(config)),
      kappa_(config.CenterFrequencyHz() / (config.profile.start_frequency_ghz * 1e9)),
      chirp_time_(config.ChirpTime()),
      multi_peak_fraction_(config.processing.multi_peak_fraction),
      fft_(config.processing.angle_fft_size) {
  // The azimuth row is the lowest z; the elevated row the next z above it.
  double z_low = std::numeric_limits<double>::max(), y0 = -std::numeric_limits<double>::max();
  for (const VirtualChannel& vc : channels_)
    z_low = std::min(z_low, vc.position_half_wavelengths.z());
  double z_high = std::numeric_limits<double>::max();
  for (const VirtualChannel& vc : channels_) {
    const Eigen::Vector3d& p = vc.position_half_wavelengths;
    if (p.z() > z_low + 0.5) z_high = std::min(z_high, p.z());
    y0 = std::max(y0, p.y());
  }
  for (size_t v = 0; v < channels_.size(); ++v) {
    const Eigen::Vector3d& p = channels_[v].position_half_wavelengths;
    const int k = static_cast<int>(std::lround(y0 - p.y()));
    if (std::abs(p.z() - z_low) < 0.5) {
      azimuth_channel_.push_back(static_cast<int>(v));
      azimuth_index_.push_back(k);
    } else if (std::abs(p.z() - z_high) < 0.5) {
      elevation_channel_.push_back(static_cast<int>(v));
      elevation_index_.push_back(k);
    }
  }
  if (!elevation_index_.empty()) elevation_dz_ = z_high - z_low;
  for (int k : azimuth_index_) {
    if (k >= static_cast<int>(azimuth_weight_.size())) azimuth_weight_.resize(k + 1, 0.0);
    azimuth_weight_[k] += 1;
  }
}

std::vector<AngleEstimate> AngleEstimator::Estimate(
    const std::vector<std::complex<float>>& values, double doppler_hz) const {
  const int m_size = fft_.size();
  std::vector<std::complex<float>> az(m_size), el(m_size);
  auto compensated = [&](int v) {
    const double angle = -2.0 * M_PI * doppler_hz * channels_[v].slot * chirp_time_;
    return values[v] * std::complex<float>(float(std::cos(angle)), float(std::sin(angle)));
  };
  for (size_t i = 0; i < azimuth_channel_.size(); ++i) {
    az[azimuth_index_[i] % m_size] += compensated(azimuth_channel_[i]);
  }
  for (size_t i = 0; i < elevation_channel_.size(); ++i) {
    el[elevation_index_[i] % m_size] += compensated(elevation_channel_[i]);
  }
  fft_.Forward(az.data());
  if (has_elevation()) fft_.Forward(el.data());
  std::vector<float> power(m_size);
  float max_power = 0;
  for (int m = 0; m < m_size; ++m) {
    power[m] = std::norm(az[m]);
    max_power = std::max(max_power, power[m]);
  }
  std::vector<AngleEstimate> peaks;
  if (!(max_power > 0)) return peaks;
  for (int m = 0; m < m_size; ++m) {
    const float left = power[(m + m_size - 1) % m_size], right = power[(m + 1) % m_size];
    if (power[m] < left || power[m] <= right) continue;  // local maximum (ties: the first)
    if (power[m] < multi_peak_fraction_ * max_power) continue;
    const int m_signed = m < m_size / 2 ? m : m - m_size;
    AngleEstimate e;
    e.u_y = 2.0 * m_signed / (m_size * kappa_);
    if (std::abs(e.u_y) > 1.0) continue;  // no real direction: a grating-lobe bin
    e.power_fraction = power[m] / max_power;
    if (has_elevation()) {
      const double dphi = std::arg(el[m] * std::conj(az[m]));
      e.u_z = std::clamp(-dphi / (M_PI * kappa_ * elevation_dz_), -1.0, 1.0);
      const double horizontal = 1.0 - e.u_z * e.u_z;
      if (e.u_y * e.u_y > horizontal) e.u_z = std::copysign(std::sqrt(1.0 - e.u_y * e.u_y), e.u_z);
    }
    peaks.push_back(e);
  }
  std::sort(peaks.begin(), peaks.end(), [](const AngleEstimate& a, const AngleEstimate& b) {
    return a.power_fraction > b.power_fraction;
  });
  return peaks;
}

double AngleEstimator::ArrayResponse(double u1, double u2) const {
  // sum_k w_k z^k with z = exp(j pi kappa (u1 - u2)), by a phase recurrence (one sincos).
  const std::complex<double> step = std::polar(1.0, M_PI * kappa_ * (u1 - u2));
  std::complex<double> sum(0, 0), z(1, 0);
  for (double w : azimuth_weight_) {
    sum += w * z;
    z *= step;
  }
  const double n = static_cast<double>(azimuth_index_.size());
  return std::norm(sum) / (n * n);
}

}  // namespace millimap
