#include "sim/radar/directive_scattering.h"

#include <cmath>

namespace millimap {

double DirectiveLobeDensity(double cos_psi, double alpha) {
  const double half = 0.5 * (1.0 + cos_psi);
  return (alpha + 1.0) / (4.0 * M_PI) * std::pow(half > 0 ? half : 0.0, alpha);
}

}  // namespace millimap
