#include "sim/radar/synthesis/ti_range_profile.h"

#include <algorithm>
#include <cmath>

namespace millimap {

bool TiRangeProfileScaling::IsValid(std::string* error) const {
  auto fail = [&](const char* what) {
    if (error != nullptr) *error = what;
    return false;
  };
  if (!std::isfinite(adc_full_scale_dbm)) return fail("adc_full_scale_dbm: expected a number");
  if (range_scaled_stages < 0 || range_scaled_stages > 16) {
    return fail("range_scaled_stages: expected 0 to 16");
  }
  if (doppler_fft_size < 2 || (doppler_fft_size & (doppler_fft_size - 1)) != 0) {
    return fail("doppler_fft_size: expected a power of two >= 2");
  }
  if (virtual_channels < 1) return fail("virtual_channels: expected >= 1");
  return true;
}

double TiRangeProfileScaling::RangeCodesPerSqrtW() const {
  const double full_scale_w = 1e-3 * std::pow(10.0, adc_full_scale_dbm / 10);
  return 32768.0 / std::sqrt(full_scale_w) / std::ldexp(1.0, range_scaled_stages);
}

double TiRangeProfileScaling::DopplerScale() const { return 2.0 / doppler_fft_size; }

int TiRangeProfileScaling::SumFftSize() const {
  int m = 1;
  while (m < virtual_channels) m *= 2;
  return m;
}

std::vector<float> TiRangeProfileDb(const std::vector<std::complex<double>>& zero_doppler,
                                    int channels, int bins, const TiRangeProfileScaling& scaling) {
  std::vector<double> sum(static_cast<size_t>(bins), 0.0);
  for (int v = 0; v < channels; ++v) {
    const std::complex<double>* x = &zero_doppler[static_cast<size_t>(v) * bins];
    for (int k = 0; k < bins; ++k) {
      // log2 |X| = 0.5 log2 |X|^2; under one code the HWA's unsigned log2 output is 0.
      sum[k] += std::max(0.0, 0.5 * std::log2(std::norm(x[k])));
    }
  }
  std::vector<float> profile(static_cast<size_t>(bins));
  const double mean_scale = 512.0 / scaling.SumFftSize();
  for (int k = 0; k < bins; ++k) {
    const double q9 = std::min(65535.0, std::round(sum[k] * mean_scale));  // uint16 Q9
    profile[k] = static_cast<float>(q9 / kTiQ9PerDb);
  }
  return profile;
}

}  // namespace millimap
