#include "sim/radar/config/antenna_pattern.h"

#include <cmath>
#include <limits>

#include "sim/radar/config/radar_config.h"

namespace millimap {
namespace {

// Exponent n with cos^n(half_power) = 1/2.
double HalfPowerExponent(double half_power_deg) {
  return std::log(0.5) / std::log(std::cos(half_power_deg * M_PI / 180.0));
}

// int_{-pi/2}^{pi/2} cos^n(x) dx.
double CosinePowerIntegral(double n) {
  return std::sqrt(M_PI) * std::exp(std::lgamma(0.5 * (n + 1)) - std::lgamma(0.5 * n + 1));
}

}  // namespace

AntennaPattern::AntennaPattern(const AntennaConfig& antenna)
    : peak_gain_(std::pow(10.0, antenna.boresight_gain_dbi / 10.0)),
      azimuth_exponent_(HalfPowerExponent(antenna.azimuth_half_power_deg)),
      elevation_exponent_(HalfPowerExponent(antenna.elevation_half_power_deg)) {}

double AntennaPattern::LogShape(const Eigen::Vector3d& u) const {
  if (u.x() <= 0) return -std::numeric_limits<double>::infinity();
  const double xx = u.x() * u.x(), horizontal = xx + u.y() * u.y();
  // cos^2(phi) = x^2 / (x^2 + y^2), cos^2(theta) = (x^2 + y^2) / |u|^2.
  return 0.5 * (azimuth_exponent_ * std::log(xx / horizontal) +
                elevation_exponent_ * std::log(horizontal / (horizontal + u.z() * u.z())));
}

double AntennaPattern::Shape(const Eigen::Vector3d& u) const { return std::exp(LogShape(u)); }

double AntennaPattern::ShapeProduct(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
  if (a.x() <= 0 || b.x() <= 0) return 0.0;
  // LogShape(a) + LogShape(b) with the products inside one log per plane.
  const double ha = a.x() * a.x() + a.y() * a.y(), hb = b.x() * b.x() + b.y() * b.y();
  const double cos2_azimuths = (a.x() * a.x()) * (b.x() * b.x()) / (ha * hb);
  const double cos2_elevations = ha * hb / ((ha + a.z() * a.z()) * (hb + b.z() * b.z()));
  return std::exp(0.5 * (azimuth_exponent_ * std::log(cos2_azimuths) +
                         elevation_exponent_ * std::log(cos2_elevations)));
}

double AntennaPattern::BeamSolidAngle() const {
  return CosinePowerIntegral(azimuth_exponent_) * CosinePowerIntegral(elevation_exponent_ + 1);
}

double AntennaPattern::Efficiency() const { return peak_gain_ * BeamSolidAngle() / (4 * M_PI); }

}  // namespace millimap
