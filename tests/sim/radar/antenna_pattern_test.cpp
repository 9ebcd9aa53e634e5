#include "sim/radar/config/antenna_pattern.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/radar/config/radar_config.h"

namespace millimap {
namespace {

constexpr double kDeg = M_PI / 180;

Eigen::Vector3d AzimuthElevation(double azimuth, double elevation) {
  return {std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
          std::sin(elevation)};
}

TEST(AntennaPattern, HalfPowerAtThePublishedBeamwidths) {
  const AntennaConfig antenna;  // AWR1443BOOST: 9 dBi, +-28 deg azimuth, +-14 deg elevation
  const AntennaPattern pattern(antenna);
  EXPECT_NEAR(10 * std::log10(pattern.Gain(Eigen::Vector3d::UnitX())), 9.0, 1e-12);
  EXPECT_NEAR(pattern.Shape(AzimuthElevation(28 * kDeg, 0)), 0.5, 1e-12);
  EXPECT_NEAR(pattern.Shape(AzimuthElevation(-28 * kDeg, 0)), 0.5, 1e-12);
  EXPECT_NEAR(pattern.Shape(AzimuthElevation(0, 14 * kDeg)), 0.5, 1e-12);
  EXPECT_NEAR(pattern.Shape(AzimuthElevation(0, -14 * kDeg)), 0.5, 1e-12);
  // Separable: the corner of both half-power angles is a quarter.
  EXPECT_NEAR(pattern.Shape(AzimuthElevation(28 * kDeg, 14 * kDeg)), 0.25, 1e-12);
  EXPECT_EQ(pattern.Shape(Eigen::Vector3d(-1, 0.1, 0)), 0.0);  // behind the board
  // Both ends of a path with one exp, and the direction's length does not matter.
  const Eigen::Vector3d a = AzimuthElevation(10 * kDeg, 5 * kDeg), b(2, -0.7, 0.4);
  EXPECT_NEAR(pattern.ShapeProduct(a, b), pattern.Shape(a) * pattern.Shape(b), 1e-12);
  EXPECT_NEAR(pattern.Shape(3 * a), pattern.Shape(a), 1e-12);
}

// The pattern radiates at most what it is fed: int G dOmega = 4 pi eta with eta <= 1, by a
// midpoint sum over the sphere in ordinary polar coordinates about z (not the pattern's own
// azimuth-elevation grid), against the closed form.
TEST(AntennaPattern, IntegratesToFourPiTimesAnEfficiencyOfAtMostOne) {
  const AntennaConfig antenna;
  const AntennaPattern pattern(antenna);
  const int n_polar = 900, n_around = 1800;  // 0.2 degree steps
  double integral = 0;
  for (int i = 0; i < n_polar; ++i) {
    const double polar = (i + 0.5) * M_PI / n_polar;
    for (int j = 0; j < n_around; ++j) {
      const double around = (j + 0.5) * 2 * M_PI / n_around;
      const Eigen::Vector3d u(std::sin(polar) * std::cos(around),
                              std::sin(polar) * std::sin(around), std::cos(polar));
      integral += pattern.Gain(u) * std::sin(polar) * (M_PI / n_polar) * (2 * M_PI / n_around);
    }
  }
  const double eta = integral / (4 * M_PI);
  EXPECT_NEAR(eta, pattern.Efficiency(), 1e-3 * pattern.Efficiency());
  EXPECT_LE(eta, 1.0);
  EXPECT_GT(eta, 0.2);
  // Directivity 4 pi / Omega_A = 13.9 dBi for the cos^5.57 x cos^23.0 beam: 9 dBi realised is
  // eta = 0.33 (the board's feed, dielectric and mismatch losses).
  EXPECT_NEAR(10 * std::log10(4 * M_PI / pattern.BeamSolidAngle()), 13.88, 0.01);
  EXPECT_NEAR(eta, 0.325, 0.001);
  EXPECT_NEAR(pattern.azimuth_exponent(), std::log(0.5) / std::log(std::cos(28 * kDeg)), 1e-12);
  // The pattern the simulator used before (9 dBi, rotationally symmetric cos^2) radiated more
  // than it was fed: its directivity is only 6 (7.8 dBi), so 9 dBi meant eta = 1.32.
  EXPECT_NEAR(std::pow(10.0, 0.9) / 6.0, 1.32, 0.01);
}

}  // namespace
}  // namespace millimap
