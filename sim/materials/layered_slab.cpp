#include "sim/materials/layered_slab.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "sim/core/physical_constants.h"

namespace millimap {
namespace {

using Complex = std::complex<double>;

constexpr double kPi = 3.14159265358979323846;
const Complex kJ(0, 1);

double CheckedSinSquared(double incidence_rad) {
  if (!(incidence_rad >= 0 && incidence_rad <= kPi / 2)) {
    throw std::invalid_argument("incidence angle must be in [0, pi/2] rad, got " +
                                std::to_string(incidence_rad));
  }
  const double s = std::sin(incidence_rad);
  return s * s;
}

// Normal wavenumber in a medium, in units of the free-space wavenumber k0:
// kz / k0 = sqrt(eta - sin^2 theta) (Snell: the tangential wavenumber k0 sin(theta) is the same
// in every layer). The principal square root has Re >= 0 and Im <= 0 for Im(eta) <= 0, i.e. the
// wave exp(-j kz z) travels forward and decays: the physical branch.
Complex NormalWavenumber(Complex eta, double sin2) { return std::sqrt(eta - sin2); }

// The wave admittance of a medium (tangential H over tangential E, up to the common factor
// 1/Z0) is numerator / denominator: TE: kz/k0; TM: eta / (kz/k0). Kept as a fraction so that
// the grazing case kz = 0 causes no division by zero.
struct Admittance {
  Complex numerator;
  Complex denominator;
};

Admittance AdmittanceOf(Complex eta, Complex kz, Polarization polarization) {
  return polarization == Polarization::kTE ? Admittance{kz, 1.0} : Admittance{eta, kz};
}

// Interface from medium i to medium j, tangential fields (Y = admittance):
//   r = (Y_i - Y_j) / (Y_i + Y_j),  t = 2 Y_i / (Y_i + Y_j)  (continuity of E_t and H_t).
struct Interface {
  Complex r;
  Complex t;
};

Interface InterfaceOf(const Admittance& i, const Admittance& j) {
  const Complex a = i.numerator * j.denominator;
  const Complex b = j.numerator * i.denominator;
  if (a == b) return {0.0, 1.0};  // identical media (e.g. air to air, also at grazing incidence)
  return {(a - b) / (a + b), 2.0 * a / (a + b)};
}

}  // namespace

const char* ToString(Polarization polarization) {
  return polarization == Polarization::kTE ? "TE" : "TM";
}

std::string SlabCoefficients::ToString() const {
  std::ostringstream s;
  s << "R = " << reflection << " (|R| " << std::abs(reflection) << "), T = " << transmission
    << " (" << AmplitudeDb(transmission) << " dB)";
  return s.str();
}

double AmplitudeDb(std::complex<double> x) { return 20.0 * std::log10(std::abs(x)); }

SlabCoefficients HalfSpaceFresnel(std::complex<double> eta, double incidence_rad,
                                  Polarization polarization) {
  const double sin2 = CheckedSinSquared(incidence_rad);
  const Complex cos_theta = NormalWavenumber(1.0, sin2);  // air: kz / k0 = cos(theta)
  const Complex kz = NormalWavenumber(eta, sin2);
  const Interface face = InterfaceOf(AdmittanceOf(1.0, cos_theta, polarization),
                                     AdmittanceOf(eta, kz, polarization));
  if (polarization == Polarization::kTE) return {face.r, face.t};
  // TM: the full E amplitude is the tangential one over the cosine of the propagation angle,
  // cos(theta_1) = kz / n inside the medium, so t_full = t_tangential cos(theta) n / kz
  //   = 2 n cos(theta) / (eta cos(theta) + kz).
  const Complex n = std::sqrt(eta);
  return {face.r, 2.0 * n * cos_theta / (eta * cos_theta + kz)};
}

SlabCoefficients SingleSlabClosedForm(std::complex<double> eta, double thickness_m,
                                      double frequency_hz, double incidence_rad,
                                      Polarization polarization) {
  const double sin2 = CheckedSinSquared(incidence_rad);
  const double k0 = 2 * kPi * frequency_hz / kSpeedOfLight;
  // P.2040 section 2.2.2.2: q = (2 pi d / lambda) sqrt(eta - sin^2 theta).
  const Complex q = k0 * thickness_m * NormalWavenumber(eta, sin2);
  const Complex gamma = HalfSpaceFresnel(eta, incidence_rad, polarization).reflection;
  const Complex e1 = std::exp(-kJ * q);
  const Complex e2 = e1 * e1;
  const Complex denominator = 1.0 - gamma * gamma * e2;
  return {gamma * (1.0 - e2) / denominator, (1.0 - gamma * gamma) * e1 / denominator};
}

SlabCoefficients LayeredSlabCoefficients(const Layer* layers, size_t count, double frequency_hz,
                                         double incidence_rad, Polarization polarization) {
  const double sin2 = CheckedSinSquared(incidence_rad);
  // At grazing incidence (sin^2 theta rounds to 1) the incident air's normal wavenumber is 0 and
  // the first layer that is not air, nor of zero thickness (which is transparent, see below),
  // reflects totally, whatever lies behind it: the Fresnel limits r_TE = -1, r_TM = +1 in this
  // convention (Born & Wolf, Principles of Optics, section 1.5.2). Without such a layer the
  // stack is transparent, with no phase (kz d = 0 in air). The walk below would reach 0 / 0
  // there: behind an air gap or at a zero-thickness layer both faces reflect totally.
  if (sin2 >= 1) {
    for (size_t i = 0; i < count; ++i) {
      if (layers[i].thickness_m > 0 && layers[i].permittivity != Complex(1.0)) {
        return {polarization == Polarization::kTE ? -1.0 : 1.0, 0.0};
      }
    }
    return {0.0, 1.0};
  }
  const double k0 = 2 * kPi * frequency_hz / kSpeedOfLight;
  // Air in front and behind computed exactly as an air layer would be, so that air-to-air
  // interfaces are recognised as such (r = 0, t = 1 exactly).
  const Admittance air = AdmittanceOf(1.0, NormalWavenumber(1.0, sin2), polarization);

  // Walk from the back. State: (gamma, tau) = reflection and transmission seen from inside the
  // medium `behind` looking toward the back, referenced at its back surface; its admittance
  // and phase thickness delta = kz d. Start in the exit air: gamma = 0, tau = 1, delta = 0.
  // Adding the medium in front of it, with interface (r, t) (front medium -> behind):
  //   gamma' = (r + gamma e^{-j2 delta}) / (1 + r gamma e^{-j2 delta}),
  //   tau'   = t tau e^{-j delta} / (1 + r gamma e^{-j2 delta}),
  // the sum of the multiple reflections inside `behind` (Airy; Born & Wolf section 1.6; the
  // same result as multiplying the layers' characteristic matrices). Only decaying exponentials
  // e^{-j delta} (Im delta <= 0) appear.
  Complex gamma = 0.0;
  Complex tau = 1.0;
  Admittance behind = air;
  Complex delta = 0.0;
  for (size_t step = count + 1; step-- > 0;) {
    Admittance front = air;
    Complex front_delta = 0.0;
    if (step > 0) {
      const Layer& layer = layers[step - 1];
      const Complex kz = NormalWavenumber(layer.permittivity, sin2);
      front = AdmittanceOf(layer.permittivity, kz, polarization);
      front_delta = k0 * layer.thickness_m * kz;
    }
    const Interface face = InterfaceOf(front, behind);
    const Complex e1 = std::exp(-kJ * delta);
    const Complex round_trip = gamma * e1 * e1;
    const Complex denominator = 1.0 + face.r * round_trip;
    gamma = (face.r + round_trip) / denominator;
    tau = face.t * tau * e1 / denominator;
    behind = front;
    delta = front_delta;
  }
  return {gamma, tau};
}

}  // namespace millimap
