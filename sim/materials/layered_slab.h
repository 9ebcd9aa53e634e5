#pragma once
// Reflection and transmission of a plane wave by a planar stack of homogeneous layers between
// two air half-spaces: half-space Fresnel coefficients, the single-slab closed form of
// ITU-R P.2040 section 2.2.2.2, and the transfer-matrix method (TMM) for any number of layers.
//
// Conventions (all functions here):
//   - Time dependence exp(+j omega t), waves travel as exp(-j k z); a lossy medium has
//     Im(eta) < 0 (see itu_material.h). Incidence angle theta from the surface normal, in
//     [0, pi/2], in air.
//   - TE (perpendicular, "s"): E is normal to the plane of incidence; coefficients are ratios of
//     the E fields.
//   - TM (parallel, "p"): E lies in the plane of incidence; coefficients are ratios of the
//     TANGENTIAL E field components (the wave impedance convention of thin-film optics). Hence
//     at normal incidence TE and TM coincide: R = (1 - sqrt(eta)) / (1 + sqrt(eta)) for a
//     half-space, for both. Note: P.2040 section 2.2.1 defines the TM reflection coefficient with
//     the opposite sign (R_TM(P.2040) = -R_TM(here)); magnitudes and all transmission
//     coefficients agree. Between air half-spaces the tangential and full-field TM transmission
//     coefficients are equal (same angle on both sides).
//   - Reference planes: `reflection` relates reflected to incident field at the front surface;
//     `transmission` relates the field leaving the back surface to the incident field at the
//     front surface (at the same transverse position), as in P.2040 section 2.2.2.2: it includes
//     the phase exp(-j q) accumulated inside the layers but no free-space phase.
//   - Layers are listed front (the side the wave comes from) to back.

#include <complex>
#include <cstddef>
#include <string>
#include <vector>

namespace millimap {

enum class Polarization { kTE, kTM };

// "TE" or "TM".
const char* ToString(Polarization polarization);

// One homogeneous layer.
struct Layer {
  std::complex<double> permittivity{1, 0};  // complex relative permittivity eta (Im <= 0)
  double thickness_m = 0;                   // m, >= 0
};

struct SlabCoefficients {
  std::complex<double> reflection{0, 0};    // R, see the reference planes above
  std::complex<double> transmission{1, 0};  // T, see the reference planes above

  std::string ToString() const;
};

// Fresnel coefficients of the interface air -> half-space of permittivity `eta`
// (P.2040 section 2.2.1, TM sign as above). `transmission` is the ratio of the complete complex
// E-field amplitudes just inside and outside the interface (TE: 1 + R; TM: 2 n cos(theta) /
// (eta cos(theta) + sqrt(eta - sin^2 theta)), n = sqrt(eta)); it does not conserve |.|^2.
SlabCoefficients HalfSpaceFresnel(std::complex<double> eta, double incidence_rad,
                                  Polarization polarization);

// The closed form for one slab of permittivity `eta` and thickness `thickness_m` in air
// (P.2040 section 2.2.2.2):
//   q = (2 pi d / lambda) sqrt(eta - sin^2 theta),  Gamma = half-space reflection,
//   R = Gamma (1 - e^{-j2q}) / (1 - Gamma^2 e^{-j2q}),
//   T = (1 - Gamma^2) e^{-jq} / (1 - Gamma^2 e^{-j2q}).
SlabCoefficients SingleSlabClosedForm(std::complex<double> eta, double thickness_m,
                                      double frequency_hz, double incidence_rad,
                                      Polarization polarization);

// TMM for `count` layers between air half-spaces. Evaluated as the equivalent, numerically
// stable recursion over interfaces from the back (Rouard's method / Airy summation), which
// never forms the growing exponential exp(+j q) of a characteristic matrix: a 1.5 mm metal
// sheet (Im q ~ -8000) gives R ~ -1, T = 0 without overflow. Zero layers give R = 0, T = 1.
SlabCoefficients LayeredSlabCoefficients(const Layer* layers, size_t count, double frequency_hz,
                                         double incidence_rad, Polarization polarization);
inline SlabCoefficients LayeredSlabCoefficients(const std::vector<Layer>& layers,
                                                double frequency_hz, double incidence_rad,
                                                Polarization polarization) {
  return LayeredSlabCoefficients(layers.data(), layers.size(), frequency_hz, incidence_rad,
                                 polarization);
}

// |x| in dB: 20 log10 |x| (amplitude coefficient to power dB).
double AmplitudeDb(std::complex<double> x);

}  // namespace millimap
