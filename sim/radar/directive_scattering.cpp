#include "sim/radar/directive_scattering.h"

#include <cmath>

namespace millimap {

double RayleighRoughnessFactor(double roughness_rms_m, double cos_incidence, double wavelength_m) {
  const double g = M_PI * roughness_rms_m * cos_incidence / wavelength_m;
  return std::exp(-8.0 * g * g);
}

double DirectiveLobeDensity(double cos_psi, double alpha) {
  const double half = 0.5 * (1.0 + cos_psi);
  return (alpha + 1.0) / (4.0 * M_PI) * std::pow(half > 0 ? half : 0.0, alpha);
}

}  // namespace millimap
