#include "sim/lidar/lidar_scan.h"

#include <gtest/gtest.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <cstring>

#include "sim/lidar/lidar_bench.h"
#include "sim/scene/mesh/extrude.h"
#include "sim/smoke/smoke_fields.h"

namespace millimap {
namespace {

// A closed concrete box [-10, 5] x [-10, 10] x [-1, 4] (m) with the sensor at the origin, so
// the wall x = 5 faces the sensor at 5 m; optionally a glass pane at x = 3.
struct Room {
  TriangleMesh mesh;
  std::unique_ptr<EmbreeScene> scene;
  std::vector<LidarSurface> surfaces;
};

Room MakeRoom(bool glass) {
  Room room;
  const auto wall = SemanticClass::kWall;
  AddBox({-10.2f, -10.2f, -1.2f}, {-10, 10.2f, 4.2f}, "concrete", "back", wall,
                    &room.mesh);
  AddBox({5, -10.2f, -1.2f}, {5.2f, 10.2f, 4.2f}, "concrete", "front", wall, &room.mesh);
  AddBox({-10, -10.2f, -1.2f}, {5, -10, 4.2f}, "concrete", "right", wall, &room.mesh);
  AddBox({-10, 10, -1.2f}, {5, 10.2f, 4.2f}, "concrete", "left", wall, &room.mesh);
  AddBox({-10, -10, -1.2f}, {5, 10, -1}, "concrete", "floor", wall, &room.mesh);
  AddBox({-10, -10, 4}, {5, 10, 4.2f}, "concrete", "ceiling", wall, &room.mesh);
  if (glass) {
    AddBox({3, -10, -1}, {3.01f, 10, 4}, "glass", "pane", SemanticClass::kGlass,
                      &room.mesh);
  }
  room.scene = EmbreeScene::Create(room.mesh);
  for (const std::string& name : room.mesh.construction_names) {
    room.surfaces.push_back(name == "glass" ? LidarSurface{0.02, 0.9} : LidarSurface{0.5, 0.0});
  }
  return room;
}

double Range(const LidarPoint& p) { return std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z); }

// Points whose beam hits the front wall x = 5 (inside |y| < 9, -1 < z < 4).
std::vector<LidarPoint> FrontWallPoints(const LidarSweep& scan, double x_min) {
  std::vector<LidarPoint> out;
  for (const LidarPoint& p : scan.points) {
    if (p.x > x_min && std::abs(p.y) < 9 && p.z > -0.9 && p.z < 3.9) out.push_back(p);
  }
  return out;
}

TEST(LidarScanTest, ClearAirWallPointsLieAtTheWallRangeWithinTheNoise) {
  const Room room = MakeRoom(false);
  const LidarConfig config;
  const LidarSimulator lidar(config, *room.scene, room.surfaces);
  const LidarSweep scan = lidar.Scan(Eigen::Isometry3d::Identity(), UniformSmoke(0.0), 0, 7);
  EXPECT_EQ(scan.beams, 16 * 1800);
  EXPECT_EQ(scan.smoke_returns, 0);
  // A closed room within 15 m: every beam returns.
  EXPECT_EQ(scan.dropouts, 0) << scan.ToString();
  // For a wall point, range = 5 / (unit direction).x; the error is the N(0, 3 cm) noise.
  const auto wall = FrontWallPoints(scan, 4.0);
  ASSERT_GT(wall.size(), 1000u);
  double sum = 0, sum2 = 0;
  for (const LidarPoint& p : wall) {
    const double r = Range(p);
    const double error = r - 5.0 / (p.x / r);
    EXPECT_LT(std::abs(error), 6 * config.range_noise_sigma_m);
    sum += error;
    sum2 += error * error;
  }
  const double n = static_cast<double>(wall.size());
  const double mean = sum / n, sigma = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 4 * config.range_noise_sigma_m / std::sqrt(n));
  EXPECT_NEAR(sigma, config.range_noise_sigma_m, 0.1 * config.range_noise_sigma_m);
}

TEST(LidarScanTest, WallReturnsInUniformSmokeAreThoseTheAttenuatedLidarEquationPredicts) {
  // Uniform smoke of 18 m visibility. A beam with unit direction d meets the wall x = 5 at
  // R = 5 / d.x with incidence cos = d.x, so its echo is q = 0.5 d.x exp(-2 alpha R) / (pi R^2),
  // alpha = 0.101 /m the 905 nm extinction (soot_optics.h); it returns iff q >= q_th. q_th (0.5
  // at 9 m: 1.96e-3) exceeds the largest possible smoke echo beta / r_overlap (1.34e-3), so the
  // count of wall points is set by exp(-2 alpha R) alone: about a third of the wall's beams, the
  // ones closest to normal incidence.
  const Room room = MakeRoom(false);
  LidarConfig config;
  config.threshold_reflectance = 0.5;
  config.threshold_range_m = 9.0;
  const LidarSimulator lidar(config, *room.scene, room.surfaces);
  const double visible = ExtinctionFromVisibility(18.0);
  const SootOptics soot = SootOpticsAt(config.wavelength_nm);
  const double alpha = soot.extinction_per_visible * visible;
  ASSERT_LT(soot.BackscatterPerVisibleExtinction() * visible / config.overlap_start_m,
            config.ReceiverThreshold());
  int predicted = 0, on_wall = 0;
  for (int c = 0; c < config.AzimuthCount(); ++c) {
    for (int r = 0; r < config.ring_count; ++r) {
      const Eigen::Vector3d d = config.BeamDirection(r, c);
      if (d.x() <= 0) continue;
      const double range = 5.0 / d.x();
      const Eigen::Vector3d p = range * d;
      // The front wall's face is |y| <= 10, -1 <= z <= 4 (floor and ceiling in front).
      if (std::abs(p.y()) > 10 || p.z() < -1 || p.z() > 4) continue;
      ++on_wall;
      const double q = 0.5 * d.x() * std::exp(-2 * alpha * range) / (M_PI * range * range);
      if (q >= config.ReceiverThreshold()) ++predicted;
    }
  }
  const LidarSweep scan =
      lidar.Scan(Eigen::Isometry3d::Identity(), UniformSmoke(visible), 0, 9);
  EXPECT_EQ(scan.smoke_returns, 0);
  int measured = 0;
  for (const LidarPoint& p : scan.points) measured += p.x > 4.8;
  ASSERT_GT(predicted, on_wall / 10);
  ASSERT_LT(predicted, on_wall / 2);
  // Float rays and edges of the wall may flip a beam or two at the threshold.
  EXPECT_NEAR(measured, predicted, 2) << on_wall << " beams meet the wall";
}

TEST(LidarScanTest, SameSeedSameBytesDifferentSeedDifferentNoise) {
  const Room room = MakeRoom(true);
  const LidarSimulator lidar(LidarConfig{}, *room.scene, room.surfaces);
  const UniformSmoke smoke(ExtinctionFromVisibility(8.0));
  const LidarSweep a = lidar.Scan(Eigen::Isometry3d::Identity(), smoke, 0, 11);
  const LidarSweep b = lidar.Scan(Eigen::Isometry3d::Identity(), smoke, 0, 11);
  const LidarSweep c = lidar.Scan(Eigen::Isometry3d::Identity(), smoke, 0, 12);
  ASSERT_EQ(a.points.size(), b.points.size());
  EXPECT_EQ(0, std::memcmp(a.points.data(), b.points.data(), a.points.size() * sizeof(LidarPoint)));
  ASSERT_EQ(a.points.size(), c.points.size());
  EXPECT_NE(a.points[0].x, c.points[0].x);
}

TEST(LidarScanTest, ScansInParallelThreadsGiveTheSameBytesAsInSequence) {
  const Room room = MakeRoom(true);
  const LidarSimulator lidar(LidarConfig{}, *room.scene, room.surfaces);
  BoxSmoke smoke({{{1, -3, -1}, {3, 3, 2}, 0.8}});
  auto pose = [](int i) {
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.translation() = Eigen::Vector3d(-2.0 + 0.5 * i, 0.3 * i, 0.5);
    return p;
  };
  const int n = 3;
  std::vector<LidarSweep> sequential(n), parallel(n);
  for (int i = 0; i < n; ++i) sequential[i] = lidar.Scan(pose(i), smoke, 0.1 * i, 100 + i);
  tbb::parallel_for(0, n,
                    [&](int i) { parallel[i] = lidar.Scan(pose(i), smoke, 0.1 * i, 100 + i); });
  for (int i = 0; i < n; ++i) {
    ASSERT_EQ(sequential[i].points.size(), parallel[i].points.size());
    EXPECT_EQ(0, std::memcmp(sequential[i].points.data(), parallel[i].points.data(),
                             sequential[i].points.size() * sizeof(LidarPoint)));
  }
}

TEST(LidarScanTest, GlassWallIsMostlyInvisible) {
  const Room room = MakeRoom(true);
  const LidarSimulator lidar(LidarConfig{}, *room.scene, room.surfaces);
  const LidarSweep scan = lidar.Scan(Eigen::Isometry3d::Identity(), UniformSmoke(0.0), 0, 3);
  // Beams towards +x cross the pane at x = 3 and reach the concrete at x = 5, whose echo
  // (0.81 * 0.5 cos / (pi R^2)) beats the pane's (0.02 cos / (pi R^2)): strongest return wins.
  int on_glass = 0, beyond = 0;
  for (const LidarPoint& p : FrontWallPoints(scan, 2.5)) (p.x < 4 ? on_glass : beyond)++;
  EXPECT_GT(beyond, 1000);
  EXPECT_LT(on_glass, 0.05 * beyond) << on_glass << " on the glass, " << beyond << " beyond";
}

TEST(LidarScanTest, DenseSmokeGivesFalseReturnsInsideTheSmoke) {
  const Room room = MakeRoom(false);
  const LidarSimulator lidar(LidarConfig{}, *room.scene, room.surfaces);
  const LidarSweep scan =
      lidar.Scan(Eigen::Isometry3d::Identity(), UniformSmoke(ExtinctionFromVisibility(3.0)), 0, 5);
  EXPECT_GT(scan.smoke_returns, scan.beams / 2) << scan.ToString();
  for (size_t i = 0; i < scan.points.size(); ++i) {
    if (scan.kinds[i] != LidarReturnKind::kSmoke) continue;
    const LidarPoint& p = scan.points[i];
    // Inside the room: short of the nearest wall along the beam.
    EXPECT_LT(p.x, 5.0);
    EXPECT_LT(Range(p), 5.0);
  }
}

TEST(LidarScanTest, HotLayerHidesTheCeilingFirstThenTheWalls) {
  // A hot layer of 2 m visibility whose interface descends from 3.5 m at 2 cm/s to 0.5 m: at
  // t = 0 the up-looking beams see smoke, the down-looking ones the floor; later most do.
  const Room room = MakeRoom(false);
  const LidarSimulator lidar(LidarConfig{}, *room.scene, room.surfaces);
  HotLayerOptions o;
  o.density.visibility_m = 2.0;
  o.initial_height_m = 3.5;
  o.descent_rate_m_per_s = 0.02;
  o.min_height_m = 0.5;
  o.transition_m = 0.2;
  const HotLayerSmoke smoke(o);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation().z() = 1.0;
  const LidarSweep early = lidar.Scan(pose, smoke, 0.0, 1);
  const LidarSweep late = lidar.Scan(pose, smoke, 120.0, 1);  // interface at 1.1 m
  EXPECT_GT(late.smoke_returns, early.smoke_returns + early.beams / 4)
      << early.ToString() << " / " << late.ToString();
  for (size_t i = 0; i < early.points.size(); ++i) {
    // Below the layer (world z < 0.5 m), the beam never met smoke.
    if (early.points[i].z < -0.5) {
      EXPECT_EQ(early.kinds[i], LidarReturnKind::kSurface);
    }
  }
}

TEST(LidarBenchTest, BenchRunsAndReportsBothConditions) {
  LidarBenchOptions options;
  options.scans = 2;
  const LidarBenchResult r = BenchLidar(options);
  EXPECT_EQ(r.beams_per_scan, 28800);
  EXPECT_GT(r.scans_per_s_one_core_clear, 0);
  EXPECT_GT(r.scans_per_s_one_core_smoke, 0);
  EXPECT_GT(r.returns_per_scan_clear, 28000);  // a closed room
  EXPECT_GT(r.smoke_returns_per_scan_smoke, 0);
}

}  // namespace
}  // namespace millimap
