#pragma once
// What a smoke scenario is, as plain options: a density (visibility or soot concentration) and
// the shape it fills (everywhere, boxes, or a ceiling hot layer that descends). Parsed from YAML
// by tools/config/smoke_config; turned into a SmokeField by CreateSmokeField (smoke_field.h).

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "sim/core/field_table.h"

namespace millimap {

// Visible-light optics of smoke: the extinction alpha of a smoke field is the one at 550 nm,
// where visibility (meteorological optical range) is defined, V = ln(20) / alpha (the
// Koschmieder relation with a 5 % contrast threshold). Each sensor derives its own from it
// (sim/smoke/soot_optics.h for the lidar; sim/radar for the radar).
inline constexpr double kLn20 = 2.995732273553991;
// NIST FDS default mass extinction coefficient for soot, visible light.
inline constexpr double kDefaultMassExtinction = 8.7;  // m^2/g

// alpha = ln(20) / V, 1/m.
double ExtinctionFromVisibility(double visibility_m);
// V = ln(20) / alpha, m (infinite for alpha = 0).
double VisibilityFromExtinction(double extinction_per_m);

// How thick the smoke is. Give exactly one of visibility_m or soot_density_g_m3.
struct SmokeDensity {
  std::optional<double> visibility_m;                        // m, meteorological optical range, > 0
  std::optional<double> soot_density_g_m3;                   // g/m^3, soot mass concentration, >= 0
  double mass_extinction_m2_per_g = kDefaultMassExtinction;  // m^2/g, K_m, > 0

  // Extinction alpha, 1/m: ln(20)/V, or K_m * rho_soot (alpha = K_m rho, NIST FDS).
  double Extinction() const;
  // `key` prefixes the error, e.g. "boxes[1].density".
  bool IsValid(std::string* error, const std::string& key = "density") const;
  std::string ToString() const;
};

// An axis-aligned box filled with smoke of one density.
struct SmokeBoxOptions {
  Eigen::Vector3d center{0, 0, 0};  // m, scene frame
  Eigen::Vector3d size{1, 1, 1};    // m, edge lengths along x, y, z, each > 0
  SmokeDensity density;
  bool IsValid(std::string* error, const std::string& key) const;
};

// Smoke that pools under the ceiling: full density above an interface height, none below it,
// with a smooth transition. The interface descends as the fire fills the room:
//   z_i(t) = max(min_height, initial_height - descent_rate * t).
struct HotLayerOptions {
  SmokeDensity density;               // density well above the interface
  double initial_height_m = 2.0;      // m, interface height z at t = 0
  double descent_rate_m_per_s = 0.0;  // m/s, >= 0
  double min_height_m = 0.0;          // m, the interface stops here, <= initial_height_m
  double transition_m = 0.2;          // m, 10 % to 90 % thickness of the transition, > 0
  bool IsValid(std::string* error, const std::string& key = "hot_layer") const;
};

struct SmokeOptions {
  enum class Kind { kClear, kUniform, kBoxes, kHotLayer };
  Kind kind = Kind::kClear;
  SmokeDensity uniform;                // for kUniform
  std::vector<SmokeBoxOptions> boxes;  // for kBoxes; overlapping boxes add
  HotLayerOptions hot_layer;           // for kHotLayer

  bool IsValid(std::string* error) const;
  std::string ToString() const;
};

const char* ToString(SmokeOptions::Kind kind);

// The keys of configs/smoke/*.yaml, rules and comments. SmokeFields(): kind (a word, required,
// read first), then density: (kind uniform) and hot_layer: (kind hot_layer), each required while
// its kind is in use; boxes: is a list of maps of SmokeBoxFields(), read by the config layer.
const FieldTable<SmokeDensity>& SmokeDensityFields();
const FieldTable<SmokeBoxOptions>& SmokeBoxFields();
const FieldTable<HotLayerOptions>& HotLayerFields();
const FieldTable<SmokeOptions>& SmokeFields();

}  // namespace millimap
