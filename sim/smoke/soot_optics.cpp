#include "sim/smoke/soot_optics.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace millimap {
namespace {

struct LidarRatioSample {
  double wavelength_nm, ratio_sr;
};

// Haarig et al. 2018, mid-values of the measured ranges.
constexpr std::array<LidarRatioSample, 3> kSmokeLidarRatios{
    {{355.0, 42.5}, {532.0, 72.5}, {1064.0, 87.5}}};

// S(lambda): a power law between neighbouring samples, the end values beyond them.
double SmokeLidarRatio(double wavelength_nm) {
  if (wavelength_nm <= kSmokeLidarRatios.front().wavelength_nm) {
    return kSmokeLidarRatios.front().ratio_sr;
  }
  for (size_t i = 1; i < kSmokeLidarRatios.size(); ++i) {
    const LidarRatioSample& a = kSmokeLidarRatios[i - 1];
    const LidarRatioSample& b = kSmokeLidarRatios[i];
    if (wavelength_nm <= b.wavelength_nm) {
      const double exponent =
          std::log(b.ratio_sr / a.ratio_sr) / std::log(b.wavelength_nm / a.wavelength_nm);
      return a.ratio_sr * std::pow(wavelength_nm / a.wavelength_nm, exponent);
    }
  }
  return kSmokeLidarRatios.back().ratio_sr;
}

}  // namespace

SootOptics SootOpticsAt(double wavelength_nm) {
  SootOptics optics;
  optics.extinction_per_visible = kVisibilityWavelengthNm / wavelength_nm;  // Widmann et al.
  optics.lidar_ratio_sr = SmokeLidarRatio(wavelength_nm);
  return optics;
}

}  // namespace millimap
