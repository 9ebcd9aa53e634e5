#pragma once
// What smoke does to the 77-81 GHz radar: Rayleigh-regime absorption and scattering by soot.
// Soot particles (primary spheres 20-50 nm, aggregates up to about 1 um) are far smaller than the
// 3.8 mm wavelength (k a ~ 2e-3), so the small-sphere (Rayleigh) cross-sections hold (Bohren &
// Huffman, "Absorption and Scattering of Light by Small Particles", 1983, section 5.2):
//   C_abs = k Im(alpha_p),  C_sca = k^4 |alpha_p|^2 / (6 pi),  alpha_p = 4 pi a^3 F,
//   F = (eps - 1) / (eps + 2)  (eps = m^2, the particle's complex permittivity).
// With N = f_v / (4/3 pi a^3) particles per m^3 (f_v the volume fraction), the power
// attenuation coefficients are
//   alpha_abs = N C_abs = (6 pi / lambda) f_v Im F,   alpha_sca = 2 k^4 a^3 f_v |F|^2.
// f_v = rho_soot / rho_particle, with rho_soot from the smoke field's optical extinction
// (alpha_opt = K_m rho_soot, NIST FDS User's Guide, mass extinction 8.7 m^2/g) and
// rho_particle ~ 1.8 g/cm^3.
//
// The permittivity of soot at mm-wave is not well measured, so Im F is bounded instead of
// guessed: Im F = 3 eps'' / ((eps' + 2)^2 + eps''^2) is at most 3 / (2 (eps' + 2)) <= 0.5 for
// any eps' >= 1 (maximum at eps'' = eps' + 2), whatever the conductivity. A conducting particle
// adds magnetic-dipole (eddy-current) absorption, ~ (k a)^2 eps'' / 30 relative to the electric
// term's scale: below 5e-3 for a <= 1 um even at graphite's conductivity (2.5e5 S/m,
// eps'' ~ 6e4). We take Im F = 0.51 as a conservative upper bound and |F| <= 1 (true for
// Re eps > -1/2). The result is an upper bound on the attenuation, not an estimate.

#include <string>

namespace millimap {

struct RadarSmokeOptions {
  double mass_extinction_m2_per_g = 8.7;    // m^2/g, K_m used to turn alpha_opt into rho_soot
                                            // (NIST FDS default, as sim/smoke uses)
  double particle_density_g_m3 = 1.8e6;     // g/m^3, soot material density (~1.8 g/cm^3)
  double particle_radius_m = 1e-6;          // m, upper bound on the scattering radius
  double im_clausius_mossotti = 0.51;       // Im F bound (see above), dimensionless
  double abs_clausius_mossotti = 1.0;       // |F| bound, dimensionless

  bool IsValid(std::string* error) const;
};

// Power attenuation coefficients of soot at the radar's wavelength, per metre.
struct RadarSmokeCoefficients {
  double absorption_per_m = 0;
  double scattering_per_m = 0;
  double total_per_m() const { return absorption_per_m + scattering_per_m; }
  // One-way power attenuation in dB per metre: 10 log10(e) alpha.
  double db_per_m() const;
  std::string ToString() const;
};

// Coefficients for smoke of optical extinction `optical_extinction_per_m` (1/m, at 905 nm / the
// visible, what SmokeField::Extinction returns) at radar wavelength `wavelength_m`.
RadarSmokeCoefficients RadarSmokeAttenuation(double optical_extinction_per_m, double wavelength_m,
                                             const RadarSmokeOptions& options = {});

// alpha_radar / alpha_opt: the radar's power attenuation per unit optical extinction. The
// coefficients are linear in rho_soot, so a path's radar optical depth is this ratio times the
// smoke field's optical depth along it.
double RadarPerOpticalExtinction(double wavelength_m, const RadarSmokeOptions& options = {});

}  // namespace millimap
