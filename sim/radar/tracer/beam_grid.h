#pragma once
// The directions the path tracer launches from the transmitter: a regular grid in azimuth and
// elevation over a sector wider than the antenna's 3 dB field of view (so sidelobes exist).
// Each ray stands for the solid angle of its grid cell, dOmega = d_az * (sin el_hi - sin el_lo).

#include <Eigen/Core>

#include <string>
#include <vector>

#include "sim/core/field_table.h"

namespace millimap {

struct BeamGridOptions {
  double spacing_deg = 1.5;          // deg between neighbouring rays, in azimuth and elevation
  double azimuth_span_deg = 150.0;   // deg, total, centred on boresight (AWR1443 3 dB: ~ +-60)
  double elevation_span_deg = 80.0;  // deg, total, centred on boresight (3 dB: ~ +-29)

  bool IsValid(std::string* error) const;  // the rules of BeamGridFields()
};

// Its keys, rules and comments (sim/core/field_table.h); the radar YAML's simulation: section
// has them with a "beam_" prefix (PathTracerFields()).
const FieldTable<BeamGridOptions>& BeamGridFields();

struct BeamRay {
  Eigen::Vector3d direction;  // unit, sensor frame (x boresight, y left, z up)
  double solid_angle_sr;      // of the ray's grid cell
};

std::vector<BeamRay> MakeBeamGrid(const BeamGridOptions& options);

}  // namespace millimap
