#pragma once
// What one lidar beam returns: the strongest echo of the surfaces it meets (attenuated by the
// smoke both ways) or of the smoke itself, or nothing. The model is Hahner et al., ICCV 2021
// ("Fog Simulation on Real LiDAR Point Clouds"), after Rasshofer et al. 2011:
//
//   P_R(R) = C_A P0 * integral_0^{2R/c} H_C(R - c t / 2) H_T(t) dt
//
// with the pulse H_T(t) = sin^2(pi t / (2 tau_H)) for 0 <= t <= 2 tau_H (tau_H: half-power
// width) and the channel response H_C(r) = xi(r) beta(r) exp(-2 tau(r)) / r^2, where xi is the
// transmitter/receiver overlap (crossover function) and tau(r) the one-way optical depth.
// Smoke is soot, not fog: at the lidar's wavelength (905 nm) its extinction is 550 / 905 of the
// smoke field's visible one and its backscatter beta = alpha / S with soot's lidar ratio S = 84 sr
// (sim/smoke/soot_optics.h; Hahner et al. model fog: beta = 0.046 / V = alpha / 65 sr).
// Substituting r = R - c t / 2 (dt = 2 dr / c) and writing L = c tau_H (pulse length in range):
//
//   P_R(R) = C_A P0 (2/c) * integral_0^R H_C(r) sin^2(pi (R - r) / L) [0 <= R - r <= L] dr.
//
// We work with the normalised power q = P_R / (C_A P0 2/c), in 1/(m^2 sr):
//  - a Lambertian surface (beta0 = rho cos(theta) / pi, Hahner's hard target) at range R0 gives
//    a copy of the pulse peaking at R0 + L/2 with
//       q_hard = xi(R0) (rho cos(theta) / pi) exp(-2 tau(R0)) T^2 / R0^2,
//    T^2 the two-way transmittance of the glass in front of it. This is the radar-like lidar
//    equation P = C_A P0 rho / R^2 up to the common factor;
//  - the smoke gives the soft-target echo q_soft(R) = integral beta xi T^2 e^{-2 tau} / r^2
//    sin^2(pi (R - r) / L) dr, whose peak we find by discretising r.
// The receiver is calibrated on hard targets, so it reports range R_peak - L/2 for any echo.
// The threshold q_th = rho_th / (pi R_th^2) is the head-on clear-air echo of a reference target.

#include <Eigen/Core>
#include <complex>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/lidar/lidar_config.h"
#include "sim/smoke/smoke_field.h"
#include "sim/smoke/soot_optics.h"

namespace millimap {

// A surface on the beam, in order of range.
struct BeamSurface {
  double range_m = 0;        // m along the beam, > 0
  double reflectance = 0.5;  // Lambertian reflectance at 905 nm, [0, 1]
  double transmittance = 0;  // fraction passing through, [0, 1]; 0 stops the beam
  double cos_incidence = 1;  // cosine of the angle between beam and surface normal, (0, 1]
};

enum class LidarReturnKind : uint8_t { kNone = 0, kSurface = 1, kSmoke = 2 };
const char* ToString(LidarReturnKind kind);

struct BeamReturn {
  LidarReturnKind kind = LidarReturnKind::kNone;
  double range_m = 0;       // m, reported range before noise (kNone: 0)
  double power = 0;         // normalised q of the reported echo, 1/(m^2 sr)
  double intensity = 0;     // apparent reflectance q pi R^2 (= rho cos(theta) in clear air)
  int surface = -1;         // index of the reporting surface (kSurface), else -1
  double hard_power = 0;    // strongest surface echo q_hard, 1/(m^2 sr)
  double soft_power = 0;    // peak of the smoke echo q_soft (exact, to 0.1 %, whenever it could
                            // win; otherwise a lower bound)
  double soft_range_m = 0;  // reported range of that peak, m
  std::string ToString() const;
};

class BeamModel {
 public:
  // `config` must be valid (LidarConfig::IsValid).
  explicit BeamModel(const LidarConfig& config);

  // The return of a beam from `origin` along unit `direction` (scene frame) at `time_s` that
  // meets `surfaces` (sorted by range; the first opaque one, or the max_surface_layers-th, ends
  // the beam; surfaces beyond max_range_m are ignored). Thread-safe.
  BeamReturn Evaluate(const BeamSurface* surfaces, int count, const SmokeField& smoke,
                      const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                      double time_s) const;
  BeamReturn Evaluate(const std::vector<BeamSurface>& surfaces, const SmokeField& smoke,
                      const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                      double time_s) const {
    return Evaluate(surfaces.data(), static_cast<int>(surfaces.size()), smoke, origin, direction,
                    time_s);
  }

  // Overlap (crossover) function xi(r): 0 before overlap_start_m, 1 after overlap_full_m.
  double Overlap(double range_m) const;
  // q_hard of one surface: xi(R) rho cos(theta) / pi * exp(-2 tau) * two_way_transmission / R^2.
  double SurfacePower(const BeamSurface& surface, double optical_depth,
                      double two_way_transmission) const;
  double threshold() const { return threshold_; }
  const LidarConfig& config() const { return config_; }

 private:
  struct SoftPeak {
    double power = 0;
    double reported_range_m = 0;
  };
  // Peak of q_soft over the beam up to `end_m`; stops early once no later echo can exceed
  // `needed` or the peak so far.
  SoftPeak SmokeEcho(const BeamSurface* surfaces, int surface_count, double end_m,
                     const SmokeField& smoke, const Eigen::Vector3d& origin,
                     const Eigen::Vector3d& direction, double time_s, double needed) const;

  LidarConfig config_;
  SootOptics soot_;                            // soot at the lidar's wavelength
  double threshold_;                           // q_th
  double pulse_length_;                        // L = c tau_H, m
  int window_bins_;                            // M = L / dr, bins per pulse
  double step_;                                // dr = L / M, m
  std::vector<std::complex<double>> phasors_;  // exp(i 2 pi m / M), m = 0..M-1
  std::vector<double> overlap_;                // xi(r_j) at the bin centres
  std::vector<double> inverse_r2_;             // 1 / r_j^2 at the bin centres
};

}  // namespace millimap
