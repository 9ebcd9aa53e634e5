#pragma once
// Domain randomisation of a run (Tobin et al., IROS 2017: train on a spread of simulated
// worlds wide enough that the real one looks like one more draw): what differs from one radar
// rig to the next, and from one building's surfaces to another's, drawn per run from its seed.
// The ranges are configs/randomisation/*.yaml's; every draw is a physical quantity of the rig or
// the building that the simulation already models:
//   - the radar's height and pitch on its platform (the lidar rides with it, as on RadarHD's rig);
//   - each TX and RX chain's gain and phase error (AntennaConfig), which an uncalibrated board
//     keeps (raw ADC captures such as RadarHD's);
//   - the receiver's noise figure (LinkBudget);
//   - the surfaces' rms roughness, all of a building's scaled by one factor
//     (Construction::roughness_rms_m: the specular share exp(-(2 k sigma cos theta)^2), the rest
//     scattered), and the directive diffuse lobe's exponent (Degli-Esposti et al. 2007).
// A range [lo, hi] with lo == hi draws nothing: that quantity stays as configured.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/core/field_table.h"
#include "sim/scene/model/construction.h"
#include "sim/simulation/simulation.h"

namespace millimap {

struct DrawRange {
  double lo = 0, hi = 0;
  bool Fixed() const { return !(hi > lo); }
};

struct RigRandomisationOptions {
  DrawRange radar_height_m{0, 0};     // of the radar above the body frame; 0..0: as configured
  DrawRange radar_pitch_deg{0, 0};    // nose down positive (REP-103 pitch)
  DrawRange chain_gain_error_db{0, 0};   // each TX and RX chain, uniform
  DrawRange chain_phase_error_deg{0, 0};
  DrawRange noise_figure_db{0, 0};
  DrawRange roughness_scale{1, 1};    // log-uniform factor on every construction's roughness
  DrawRange diffuse_lobe_alpha{0, 0};
  bool IsValid(std::string* error) const;  // error names the key
};

// Each key of configs/randomisation/*.yaml (a range [lo, hi]), its member and the rule both
// ends obey; the config layer reads the keys from it, IsValid checks the rules.
struct DrawRangeField {
  std::string key;
  DrawRange RigRandomisationOptions::*member;
  FieldRule rule;
};
const std::vector<DrawRangeField>& RigRandomisationFields();

// What one run drew, for its record (RigDraw::ToYaml, written beside the Recording).
struct RigDraw {
  uint64_t seed = 0;
  double radar_height_m = 0, radar_pitch_deg = 0;
  std::vector<double> tx_gain_error_db, tx_phase_error_deg, rx_gain_error_db, rx_phase_error_deg;
  double noise_figure_db = 0;
  double roughness_scale = 1;
  double diffuse_lobe_alpha = 0;
  std::string ToYaml() const;
};

// Draws a rig from `seed` (Random(seed, stream kRigStream)) for `options`, starting from the
// configured values of `simulation`.
RigDraw DrawRig(const RigRandomisationOptions& ranges, const SimulationOptions& simulation,
                uint64_t seed);

// Applies `draw` to the run's options and to the building's constructions. The lidar keeps its
// offset from the radar: it moves up and tilts with it.
void ApplyRig(const RigDraw& draw, SimulationOptions* simulation, ConstructionLibrary* library);

constexpr const char* kRigFile = "rig.yaml";  // beside recording.yaml

}  // namespace millimap
