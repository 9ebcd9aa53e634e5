#pragma once
// The radiation pattern of the radar's TX and RX antennas, separable in azimuth and elevation:
//   G(u) = G0 cos^a(phi) cos^e(theta),  phi = atan2(u_y, u_x) (azimuth),
//   theta = asin(u_z / |u|) (elevation),  zero behind the board (u_x <= 0),
// with a = ln(1/2) / ln(cos phi_3dB) and e = ln(1/2) / ln(cos theta_3dB), so the gain is half its
// peak at the published half-power angles (cosine-power beams, e.g. Balanis, "Antenna Theory",
// 3rd ed., 2.14). G0 is the realised peak gain: the pattern integrates over the sphere to
// 4 pi eta, eta = G0 / D the radiation efficiency (mismatch included), D = 4 pi / Omega_A the
// directivity and Omega_A = int cos^a(phi) cos^e(theta) dOmega the beam solid angle
// (dOmega = cos theta dtheta dphi). The BOOST's series-fed patch columns make the elevation beam
// the narrow one.

#include <Eigen/Core>

namespace millimap {

struct AntennaConfig;

class AntennaPattern {
 public:
  explicit AntennaPattern(const AntennaConfig& antenna);

  // G(u) / G0 in [0, 1] toward `u` (any length, sensor frame).
  double Shape(const Eigen::Vector3d& u) const;
  // Shape(a) * Shape(b), the two ends of a path, with one exp.
  double ShapeProduct(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;
  // G(u), linear.
  double Gain(const Eigen::Vector3d& u) const { return peak_gain_ * Shape(u); }

  double peak_gain() const { return peak_gain_; }                  // G0, linear
  double azimuth_exponent() const { return azimuth_exponent_; }    // a
  double elevation_exponent() const { return elevation_exponent_; }  // e
  // Omega_A in closed form: int cos^a = sqrt(pi) Gamma((a + 1) / 2) / Gamma(a / 2 + 1) over
  // (-pi/2, pi/2), and the same with e + 1 for the elevation factor (cos theta from dOmega).
  double BeamSolidAngle() const;
  double Efficiency() const;  // eta = G0 Omega_A / (4 pi)

 private:
  // ln of Shape from the squared direction cosines' logs (both ends add before the exp).
  double LogShape(const Eigen::Vector3d& u) const;

  double peak_gain_ = 1;
  double azimuth_exponent_ = 0;
  double elevation_exponent_ = 0;
};

}  // namespace millimap
