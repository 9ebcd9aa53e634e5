#pragma once
// Radar reflection and transmission of every construction of a scene at the carrier frequency,
// tabulated against the incidence angle for both polarisations (transfer-matrix method,
// sim/materials), so the path tracer looks them up instead of recomputing per hit. The table is
// fine (0.09 degree steps by default): multi-layer walls with air gaps of many wavelengths
// (a 75 mm stud cavity is 20 lambda) make the coefficients swing within a few degrees.

#include <complex>
#include <string>
#include <vector>

#include "sim/scene/model/construction.h"

namespace millimap {

struct SurfaceCoefficients {
  std::complex<double> r_te, r_tm;  // amplitude reflection, TE (s) and TM (p)
  std::complex<double> t_te, t_tm;  // amplitude transmission
};

class SurfaceResponseTable {
 public:
  // One row per name of `construction_names` (a TriangleMesh's), at `frequency_hz`; `samples`
  // incidence angles evenly over [0, 90] degrees. Unknown names are an InputError.
  SurfaceResponseTable(const std::vector<std::string>& construction_names,
                       const ConstructionLibrary& library, double frequency_hz, int samples = 1024);

  // Coefficients of construction `index` at incidence angle theta_i in [0, pi/2] rad (linear
  // interpolation).
  SurfaceCoefficients At(uint16_t index, double incidence_rad) const;
  // max |t_te|^2, |t_tm|^2 over every construction and tabulated angle: no interpolated or
  // polarisation-mixed transmission exceeds it.
  double MaxTransmission2() const { return max_transmission2_; }
  // The construction itself (roughness, lobe), by the same index.
  const Construction& construction(uint16_t index) const { return *constructions_.at(index); }

 private:
  int samples_;
  std::vector<const Construction*> constructions_;
  std::vector<SurfaceCoefficients> table_;  // [construction][sample]
  double max_transmission2_ = 0;
};

}  // namespace millimap
