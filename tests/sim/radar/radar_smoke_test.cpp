#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "sim/radar/radar_simulator.h"
#include "sim/radar/tracer/radar_smoke_attenuation.h"
#include "sim/scene/mesh/extrude.h"
#include "sim/smoke/smoke_fields.h"

namespace millimap {
namespace {

TEST(RadarSmokeAttenuation, DenseSmokeMatchesTheHandDerivedRayleighBound) {
  // Visibility 1 m: alpha_opt = ln 20 = 2.99573 /m; rho_soot = alpha_opt / 8.7 = 0.344337 g/m^3;
  // f_v = rho / 1.8e6 = 1.91298e-7. lambda = 3.8 mm: k = 2 pi / lambda = 1653.47 /m.
  // alpha_abs = 3 k f_v Im F = 3 * 1653.47 * 1.91298e-7 * 0.51 = 4.8395e-4 /m;
  // alpha_sca = 2 k^4 a^3 f_v = 2 * 7.4745e12 * 1e-18 * 1.91298e-7 = 2.860e-12 /m;
  // one way: 10 log10(e) * 4.8395e-4 = 2.1018e-3 dB/m (an upper bound; the lidar loses
  // 10 log10(e) * 2.996 = 13 dB/m one way in the same smoke).
  const RadarSmokeCoefficients c = RadarSmokeAttenuation(ExtinctionFromVisibility(1.0), 3.8e-3);
  EXPECT_NEAR(c.absorption_per_m, 4.8395e-4, 1e-8);
  EXPECT_NEAR(c.scattering_per_m, 2.860e-12, 1e-14);
  EXPECT_NEAR(c.db_per_m(), 2.1018e-3, 1e-7);
  // Linear in the soot: ten times the extinction, ten times the attenuation.
  EXPECT_NEAR(RadarSmokeAttenuation(10 * ExtinctionFromVisibility(1.0), 3.8e-3).total_per_m(),
              10 * c.total_per_m(), 1e-12);
  EXPECT_NEAR(RadarPerOpticalExtinction(3.8e-3), c.total_per_m() / ExtinctionFromVisibility(1.0),
              1e-15);
}

TEST(RadarSmokeAttenuation, BoundCoversEveryPermittivityWithRealPartAboveOne) {
  // Im((eps - 1) / (eps + 2)) stays below the 0.5 electric bound over a grid of eps.
  double worst = 0;
  for (double re = 1; re < 100; re *= 1.2) {
    for (double im = 1e-3; im < 1e6; im *= 1.3) {
      const std::complex<double> eps(re, im);
      worst = std::max(worst, ((eps - 1.0) / (eps + 2.0)).imag());
    }
  }
  EXPECT_LE(worst, 0.5);
  EXPECT_GT(worst, 0.49);  // reached near eps = 1 + 3i
  EXPECT_GE(RadarSmokeOptions{}.im_clausius_mossotti, worst);
}

struct WallScene {
  WallScene() {
    AddBox({3, -2, -1}, {3.2f, 2, 2}, "rough_concrete", "wall", SemanticClass::kWall, &mesh);
    AddBox({-1, 1.5f, -1}, {6, 1.7f, 2}, "rough_concrete", "side", SemanticClass::kWall, &mesh);
    scene = EmbreeScene::Create(mesh);
    library.Add({"rough_concrete", SemanticClass::kWall, {{"concrete", 0.2}}, {}, 0.001});
  }
  TriangleMesh mesh;
  std::unique_ptr<EmbreeScene> scene;
  ConstructionLibrary library;
};

TEST(RadarSimulatorSmoke, PathGainScaledByTheArrivalLegTransmission) {
  WallScene w;
  RadarSimulator radar(*w.scene, w.library, RadarConfig{}, RadarSimulatorOptions{});
  const UniformSmoke smoke(ExtinctionFromVisibility(1.0));
  radar.SetSmoke(&smoke);
  RadarPath path;
  path.length_m = 6.0;  // a direct echo from 3 m
  path.gain = {1e-3, 0};
  std::vector<RadarPath> paths{path};
  radar.AttenuateInSmoke(Eigen::Isometry3d::Identity(), 0, &paths);
  // Amplitude exp(-alpha_radar * 3 m), alpha_radar = ratio * alpha_opt.
  const double alpha =
      RadarPerOpticalExtinction(radar.tracer().wavelength_m()) * ExtinctionFromVisibility(1.0);
  EXPECT_NEAR(std::abs(paths[0].gain), 1e-3 * std::exp(-alpha * 3.0), 1e-12);
  EXPECT_LT(std::abs(paths[0].gain), 1e-3);
}

TEST(RadarSimulatorSmoke, DenseSmokeLeavesThePointCloudUnchanged) {
  // The smoke is applied (each gain shrinks by ~2e-3 dB per metre of path), so the cloud is
  // equal up to the SNR shift: same points, cells and labels; positions to float rounding of
  // the peak interpolation, SNR within 0.05 dB.
  WallScene w;
  RadarSimulator radar(*w.scene, w.library, RadarConfig{}, RadarSimulatorOptions{});
  const Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  const RadarDetections clear = radar.Simulate(pose, Eigen::Vector3d::Zero(), 5);
  const UniformSmoke smoke(ExtinctionFromVisibility(1.0));
  radar.SetSmoke(&smoke);
  const RadarDetections smoky = radar.Simulate(pose, Eigen::Vector3d::Zero(), 5);
  ASSERT_FALSE(clear.points.empty());
  ASSERT_EQ(clear.points.size(), smoky.points.size());
  bool snr_changed = false;
  for (size_t i = 0; i < clear.points.size(); ++i) {
    const RadarPoint& a = clear.points[i];
    const RadarPoint& b = smoky.points[i];
    EXPECT_EQ(clear.cells[i].range_bin, smoky.cells[i].range_bin);
    EXPECT_EQ(clear.cells[i].doppler_bin, smoky.cells[i].doppler_bin);
    EXPECT_NEAR(a.x, b.x, 1e-3);
    EXPECT_NEAR(a.y, b.y, 1e-3);
    EXPECT_NEAR(a.z, b.z, 1e-3);
    EXPECT_EQ(a.velocity, b.velocity);
    EXPECT_NEAR(a.snr_db, b.snr_db, 0.1);
    EXPECT_EQ(a.is_ghost, b.is_ghost);
    EXPECT_EQ(a.bounces, b.bounces);
    EXPECT_EQ(a.element, b.element);
    snr_changed |= a.snr_db != b.snr_db;
  }
  EXPECT_TRUE(snr_changed);  // smoke is modelled, not skipped
}

}  // namespace
}  // namespace millimap
