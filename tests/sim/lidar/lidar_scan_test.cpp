#include "sim/lidar/lidar_scan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "sim/lidar/lidar_bench.h"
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
  AddAxisAlignedBox({-10.2f, -10.2f, -1.2f}, {-10, 10.2f, 4.2f}, "concrete", "back", wall,
                    &room.mesh);
  AddAxisAlignedBox({5, -10.2f, -1.2f}, {5.2f, 10.2f, 4.2f}, "concrete", "front", wall, &room.mesh);
  AddAxisAlignedBox({-10, -10.2f, -1.2f}, {5, -10, 4.2f}, "concrete", "right", wall, &room.mesh);
  AddAxisAlignedBox({-10, 10, -1.2f}, {5, 10.2f, 4.2f}, "concrete", "left", wall, &room.mesh);
  AddAxisAlignedBox({-10, -10, -1.2f}, {5, 10, -1}, "concrete", "floor", wall, &room.mesh);
  AddAxisAlignedBox({-10, -10, 4}, {5, 10, 4.2f}, "concrete", "ceiling", wall, &room.mesh);
  if (glass) {
    AddAxisAlignedBox({3, -10, -1}, {3.01f, 10, 4}, "glass", "pane", SemanticClass::kGlass,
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
std::vector<LidarPoint> FrontWallPoints(const LidarScan& scan, double x_min) {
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
  const LidarScan scan = lidar.Scan(Eigen::Isometry3d::Identity(), UniformSmoke(0.0), 0, 7);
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

TEST(LidarScanTest, SameSeedSameBytesDifferentSeedDifferentNoise) {
  const Room room = MakeRoom(true);
  const LidarSimulator lidar(LidarConfig{}, *room.scene, room.surfaces);
  const UniformSmoke smoke(ExtinctionFromVisibility(8.0));
  const LidarScan a = lidar.Scan(Eigen::Isometry3d::Identity(), smoke, 0, 11);
  const LidarScan b = lidar.Scan(Eigen::Isometry3d::Identity(), smoke, 0, 11);
  const LidarScan c = lidar.Scan(Eigen::Isometry3d::Identity(), smoke, 0, 12);
  ASSERT_EQ(a.points.size(), b.points.size());
  EXPECT_EQ(0, std::memcmp(a.points.data(), b.points.data(), a.points.size() * sizeof(LidarPoint)));
  ASSERT_EQ(a.points.size(), c.points.size());
  EXPECT_NE(a.points[0].x, c.points[0].x);
}

TEST(LidarScanTest, GlassWallIsMostlyInvisible) {
  const Room room = MakeRoom(true);
  const LidarSimulator lidar(LidarConfig{}, *room.scene, room.surfaces);
  const LidarScan scan = lidar.Scan(Eigen::Isometry3d::Identity(), UniformSmoke(0.0), 0, 3);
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
  const LidarScan scan =
      lidar.Scan(Eigen::Isometry3d::Identity(), UniformSmoke(ExtinctionFromVisibility(3.0)), 0, 5);
  EXPECT_GT(scan.smoke_returns, scan.beams / 2) << scan.ToString();
  for (const LidarPoint& p : scan.points) {
    if (p.kind != LidarReturnKind::kSmoke) continue;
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
  const LidarScan early = lidar.Scan(pose, smoke, 0.0, 1);
  const LidarScan late = lidar.Scan(pose, smoke, 120.0, 1);  // interface at 1.1 m
  EXPECT_GT(late.smoke_returns, early.smoke_returns + early.beams / 4)
      << early.ToString() << " / " << late.ToString();
  for (const LidarPoint& p : early.points) {
    // Below the layer (world z < 0.5 m), the beam never met smoke.
    if (p.z < -0.5) {
      EXPECT_EQ(p.kind, LidarReturnKind::kSurface);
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
