#include "sim/radar/tracer/beam_grid.h"

#include <cmath>

namespace millimap {

bool BeamGridOptions::IsValid(std::string* error) const {
  auto fail = [error](const char* what) {
    if (error != nullptr) *error = what;
    return false;
  };
  if (!(spacing_deg > 0 && spacing_deg <= 10)) return fail("spacing_deg: expected in (0, 10]");
  if (!(azimuth_span_deg > 0 && azimuth_span_deg <= 360))
    return fail("azimuth_span_deg: expected in (0, 360]");
  if (!(elevation_span_deg > 0 && elevation_span_deg < 180))
    return fail("elevation_span_deg: expected in (0, 180)");
  return true;
}

std::vector<BeamRay> MakeBeamGrid(const BeamGridOptions& options) {
  const double d = options.spacing_deg * M_PI / 180.0;
  const int n_az =
      std::max(1, static_cast<int>(std::lround(options.azimuth_span_deg / options.spacing_deg)));
  const int n_el =
      std::max(1, static_cast<int>(std::lround(options.elevation_span_deg / options.spacing_deg)));
  const double az0 = -0.5 * n_az * d;
  const double el0 = -0.5 * n_el * d;
  std::vector<BeamRay> rays;
  rays.reserve(static_cast<size_t>(n_az) * n_el);
  for (int j = 0; j < n_el; ++j) {
    const double el_lo = el0 + j * d;
    const double el = el_lo + 0.5 * d;
    const double cell = d * (std::sin(el_lo + d) - std::sin(el_lo));
    for (int i = 0; i < n_az; ++i) {
      const double az = az0 + (i + 0.5) * d;
      rays.push_back({Eigen::Vector3d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                                      std::sin(el)),
                      cell});
    }
  }
  return rays;
}

}  // namespace millimap
