#include "sim/lidar/lidar_beam.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/smoke/smoke_fields.h"

namespace millimap {
namespace {

const Eigen::Vector3d kOrigin(0, 0, 1);
const Eigen::Vector3d kForward(1, 0, 0);

BeamSurface Wall(double range, double reflectance, double cos_incidence = 1.0) {
  BeamSurface s;
  s.range_m = range;
  s.reflectance = reflectance;
  s.transmittance = 0.0;
  s.cos_incidence = cos_incidence;
  return s;
}

TEST(BeamModelTest, ClearAirWallReturnsAtItsRangeWithTheLidarEquationPower) {
  const BeamModel model{LidarConfig{}};
  const UniformSmoke clear(0.0);
  const BeamReturn r = model.Evaluate({Wall(7.3, 0.5, 0.8)}, clear, kOrigin, kForward, 0);
  ASSERT_EQ(r.kind, LidarReturnKind::kSurface) << r.ToString();
  EXPECT_DOUBLE_EQ(r.range_m, 7.3);
  // q = rho cos / (pi R^2); intensity = q pi R^2 = rho cos.
  EXPECT_NEAR(r.power, 0.5 * 0.8 / (M_PI * 7.3 * 7.3), 1e-15);
  EXPECT_NEAR(r.intensity, 0.4, 1e-12);
  EXPECT_EQ(r.soft_power, 0.0);
}

TEST(BeamModelTest, ThresholdIsTheReferenceTargetAtItsRange) {
  LidarConfig config;
  config.max_range_m = 150;  // threshold 10 % at 100 m
  const BeamModel model(config);
  const UniformSmoke clear(0.0);
  EXPECT_EQ(model.Evaluate({Wall(99, 0.1)}, clear, kOrigin, kForward, 0).kind,
            LidarReturnKind::kSurface);
  EXPECT_EQ(model.Evaluate({Wall(101, 0.1)}, clear, kOrigin, kForward, 0).kind,
            LidarReturnKind::kNone);
  // Nothing closer than the overlap start is seen (xi = 0).
  EXPECT_EQ(model.Evaluate({Wall(0.5, 0.9)}, clear, kOrigin, kForward, 0).kind,
            LidarReturnKind::kNone);
  EXPECT_EQ(model.Evaluate({}, clear, kOrigin, kForward, 0).kind, LidarReturnKind::kNone);
}

TEST(BeamModelTest, FractionOfWallReturnsInUniformSmokeMatchesTheAttenuatedLidarEquation) {
  // A flat wall at perpendicular distance d, swept by beams at azimuth phi in [-60, 60] deg:
  // range R = d / cos(phi), incidence cos(phi), so the hard echo is
  //   q(phi) = rho cos(phi) exp(-2 alpha d / cos(phi)) / (pi (d / cos(phi))^2),
  // falling with |phi|. Beams return while q >= q_th; the fraction is phi* / 60 deg with
  // q(phi*) = q_th, alpha the extinction at 905 nm (550 / 905 of the visible one, soot_optics.h).
  // The threshold (0.5 at 8 m: q_th = 2.49e-3) exceeds the largest possible smoke echo
  // beta / r_overlap = 6.5e-4 (q_soft <= integral from r1 of beta / r^2 dr), so no false return
  // can compete and the fraction is set by exp(-2 alpha R) alone.
  LidarConfig config;
  config.threshold_reflectance = 0.5;
  config.threshold_range_m = 8.0;
  const BeamModel model(config);
  const double d = 5.0, rho = 0.8, visibility = 30.0;
  const double alpha = ExtinctionFromVisibility(visibility);  // visible
  const SootOptics soot = SootOpticsAt(config.wavelength_nm);
  ASSERT_LT(soot.BackscatterPerVisibleExtinction() * alpha / config.overlap_start_m,
            model.threshold());

  auto predicted_fraction = [&](double a) {
    auto q = [&](double phi) {
      const double c = std::cos(phi), range = d / c;
      return rho * c * std::exp(-2 * a * range) / (M_PI * range * range);
    };
    double lo = 0, hi = M_PI / 3;  // q(lo) >= q_th > q(hi)
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (lo + hi);
      (q(mid) >= model.threshold() ? lo : hi) = mid;
    }
    return lo / (M_PI / 3);
  };
  auto measured_fraction = [&](const SmokeField& smoke) {
    const int n = 2000;
    int returns = 0;
    for (int i = 0; i < n; ++i) {
      const double phi = -M_PI / 3 + (2 * M_PI / 3) * (i + 0.5) / n;
      const Eigen::Vector3d dir(std::cos(phi), std::sin(phi), 0);
      const BeamReturn r =
          model.Evaluate({Wall(d / std::cos(phi), rho, std::cos(phi))}, smoke, kOrigin, dir, 0);
      EXPECT_NE(r.kind, LidarReturnKind::kSmoke);
      if (r.kind == LidarReturnKind::kSurface) ++returns;
    }
    return static_cast<double>(returns) / n;
  };
  const double in_smoke = predicted_fraction(soot.extinction_per_visible * alpha);
  const double in_clear = predicted_fraction(0.0);
  ASSERT_GT(in_smoke, 0.05);
  ASSERT_LT(in_smoke, in_clear - 0.1);
  EXPECT_NEAR(measured_fraction(UniformSmoke(alpha)), in_smoke, 1.5 / 2000);
  EXPECT_NEAR(measured_fraction(UniformSmoke(0.0)), in_clear, 1.5 / 2000);
}

TEST(BeamModelTest, DenseSmokeGivesFalseReturnsInsideTheSmoke) {
  const BeamModel model{LidarConfig{}};
  const UniformSmoke smoke(ExtinctionFromVisibility(5.0));
  // Wall at 15 m: alpha = 0.608 x 0.599 /m at 905 nm, exp(-2 alpha R) = exp(-10.9) leaves the
  // wall far below the smoke's own echo.
  const BeamReturn r = model.Evaluate({Wall(15.0, 0.5)}, smoke, kOrigin, kForward, 0);
  ASSERT_EQ(r.kind, LidarReturnKind::kSmoke) << r.ToString();
  EXPECT_LT(r.range_m, 15.0);
  EXPECT_GT(r.range_m, 0.0);
  EXPECT_GT(r.power, r.hard_power);
  EXPECT_GE(r.power, model.threshold());
  // A near, bright wall still beats the smoke: the strongest echo wins.
  const BeamReturn near = model.Evaluate({Wall(1.5, 0.9)}, smoke, kOrigin, kForward, 0);
  EXPECT_EQ(near.kind, LidarReturnKind::kSurface) << near.ToString();
}

TEST(BeamModelTest, SmokeEchoPeakMatchesDirectQuadratureOfTheSoftTargetIntegral) {
  // q_soft(R) = integral_{r1}^{R} beta xi(r) exp(-2 alpha r) / r^2 sin^2(pi (R - r) / L) dr,
  // alpha and beta of soot at 905 nm, evaluated by brute force on a 1 mm grid for R every 1 cm;
  // peak and range must agree with the sliding-window sum on the 5 cm grid.
  const LidarConfig config;
  const BeamModel model(config);
  const double visible = ExtinctionFromVisibility(3.0);
  const SootOptics soot = SootOpticsAt(config.wavelength_nm);
  const double alpha = soot.extinction_per_visible * visible;
  const double beta = alpha / soot.lidar_ratio_sr;
  const double L = config.PulseRangeLength();
  double best = 0, best_r = 0;
  for (double R = config.overlap_start_m; R < 12.0; R += 0.01) {
    double q = 0;
    const double dr = 0.001;
    for (double r = config.overlap_start_m + 0.5 * dr; r < R; r += dr) {
      if (R - r > L) continue;
      const double w = std::sin(M_PI * (R - r) / L);
      q += beta * model.Overlap(r) * std::exp(-2 * alpha * r) / (r * r) * w * w * dr;
    }
    if (q > best) {
      best = q;
      best_r = R - 0.5 * L;
    }
  }
  const BeamReturn r =
      model.Evaluate({Wall(40.0, 0.5)}, UniformSmoke(visible), kOrigin, kForward, 0);
  EXPECT_NEAR(r.soft_power, best, 0.01 * best);
  EXPECT_NEAR(r.soft_range_m, best_r, 0.06);
}

TEST(BeamModelTest, SmokeAttenuatesAtTheLidarWavelength) {
  // Visibility 10 m: alpha = ln 20 / 10 = 0.2996 /m visible, 0.1821 /m at 905 nm (x 550 / 905),
  // so a wall at 6 m comes back with exp(-2 x 0.1821 x 6) = 0.1124 of its clear-air echo
  // (the visible alpha would give 0.0275). A 1550 nm lidar sees through more: x 550 / 1550.
  // (Whether the wall or the smoke's own echo is reported does not matter here.)
  LidarConfig config;
  const BeamModel model(config);
  const UniformSmoke smoke(ExtinctionFromVisibility(10.0));
  const double clear = 0.5 / (M_PI * 36);
  const BeamReturn r = model.Evaluate({Wall(6.0, 0.5)}, smoke, kOrigin, kForward, 0);
  EXPECT_NEAR(r.hard_power / clear, std::exp(-2 * 0.29957 * 550.0 / 905.0 * 6), 1e-4);
  config.wavelength_nm = 1550;
  const BeamReturn far = BeamModel(config).Evaluate({Wall(6.0, 0.5)}, smoke, kOrigin, kForward, 0);
  EXPECT_NEAR(far.hard_power / clear, std::exp(-2 * 0.29957 * 550.0 / 1550.0 * 6), 1e-4);
}

TEST(BeamModelTest, GlassPassesTheBeamAndTheWallBehindWins) {
  const BeamModel model{LidarConfig{}};
  const UniformSmoke clear(0.0);
  BeamSurface glass = Wall(3.0, 0.02);
  glass.transmittance = 0.9;
  const BeamReturn r = model.Evaluate({glass, Wall(6.0, 0.5)}, clear, kOrigin, kForward, 0);
  ASSERT_EQ(r.kind, LidarReturnKind::kSurface);
  EXPECT_EQ(r.surface, 1);
  // Through the pane and back: T^2 = 0.81.
  EXPECT_NEAR(r.power, 0.81 * 0.5 / (M_PI * 36), 1e-15);
  // With nothing behind it, the pane's weak echo (0.02 / (pi 9) = 7e-4) clears the threshold
  // (3.2e-6): glass is seen head-on when nothing brighter lies beyond.
  EXPECT_EQ(model.Evaluate({glass}, clear, kOrigin, kForward, 0).kind, LidarReturnKind::kSurface);
}

}  // namespace
}  // namespace millimap
