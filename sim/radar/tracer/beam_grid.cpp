#include "sim/radar/tracer/beam_grid.h"

#include <cmath>

namespace millimap {

const FieldTable<BeamGridOptions>& BeamGridFields() {
  using B = BeamGridOptions;
  static const FieldTable<BeamGridOptions> table = {
      Field("spacing_deg", &B::spacing_deg, Within("(]", 0, 10),
            "launch-ray spacing in azimuth and elevation, deg; also the reception-sphere angle"),
      Field("azimuth_span_deg", &B::azimuth_span_deg, Within("(]", 0, 360),
            "launched sector, deg, wider than the +-60 deg 3 dB field of view (sidelobes)"),
      Field("elevation_span_deg", &B::elevation_span_deg, Within("()", 0, 180),
            "launched sector in elevation, deg (3 dB: about +-29 deg)"),
  };
  return table;
}

bool BeamGridOptions::IsValid(std::string* error) const {
  return CheckFields(BeamGridFields(), *this, error);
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
