#pragma once
// One propagation path from the radar's transmitter to its receiver, as the path tracer finds it
// and the signal synthesis consumes it. Directions are in the sensor frame (REP-103: x forward
// along boresight, y left, z up).
//
// Contract for `gain`: the received power of the path is
//   P_rx = P_tx * G_tx(departure) * G_rx(arrival) * |gain|^2,
// so gain is the dimensionless complex propagation factor without antenna gains. Examples:
//   - specular reflection off a large plate, total path length d (image method, Friis):
//       gain = Gamma * lambda / (4 pi d);
//   - a point target of radar cross-section sigma at range R (radar equation):
//       gain = sqrt(sigma) * lambda / ((4 pi)^(3/2) R^2).
// The phase of `gain` holds reflection phases only; the propagation phase 2 pi d / lambda is
// applied by the synthesis from `length_m` across the chirp.

#include <Eigen/Core>

#include <complex>
#include <cstdint>
#include <string>

#include "sim/core/semantic_class.h"

namespace millimap {

// The last reflection of a path at the carrier, so a consumer can re-evaluate the layered
// construction's reflection at other frequencies of the chirp (range_profile_simulator.h):
// r = te_share R_TE(theta) + (1 - te_share) R_TM(theta) is the factor the tracer put in `gain`.
struct PathReflection {
  int32_t construction = -1;           // TriangleMesh::construction_names index; -1: none known
  double incidence_rad = 0;            // angle of incidence at that surface, rad
  double te_share = 1;                 // share of the field in TE (s) polarisation, [0, 1]
  std::complex<double> coefficient{1, 0};  // r at the carrier, as applied to `gain`
};

struct RadarPath {
  double length_m = 0;                       // total length TX -> ... -> RX, m
  Eigen::Vector3d departure{1, 0, 0};        // unit vector leaving the TX
  Eigen::Vector3d arrival{1, 0, 0};          // unit vector from the RX toward the last hit
  std::complex<double> gain{0, 0};           // see the contract above
  double doppler_hz = 0;                     // Doppler shift from the sensor's own motion
  int bounces = 1;                           // surface interactions on the way (1 = direct echo)
  uint32_t last_element = 0;  // element index (TriangleMesh::element_ids) last touched
  SemanticClass last_class = SemanticClass::kOther;
  PathReflection last_reflection;            // the last reflecting surface's coefficient

  std::string ToString() const;
};

}  // namespace millimap
