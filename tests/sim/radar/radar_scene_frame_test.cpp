// End to end on a small scene: the path tracer's paths through the signal chain.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sim/materials/construction_response.h"
#include "sim/radar/detection/radar_signal_chain.h"
#include "sim/radar/tracer/path_tracer.h"
#include "tests/sim/radar/corridor_fixture.h"

namespace millimap {
namespace {

TEST(RadarSceneFrame, CorridorGivesWallPointsAndGhostsBehindTheWalls) {
  // A corridor 2 m wide along x (rough concrete walls at y = +-1, an end wall 5 m ahead), the
  // radar at the centre looking 30 degrees toward the left wall.
  const auto scene = EmbreeScene::Create(testing::CorridorMesh());
  const ConstructionLibrary library = testing::RoughConcreteLibrary();
  const RadarConfig config;
  PathTracerOptions options;
  options.beam.spacing_deg = 1.0;
  const RadarPathTracer tracer(*scene, library, config.CenterFrequencyHz(), options);
  const Eigen::Isometry3d pose = testing::CorridorRadarPose();
  const std::vector<RadarPath> paths = tracer.Trace(pose, Eigen::Vector3d::Zero());
  const RadarSignalChain chain(config);
  const RadarDetections frame = chain.ProcessFrame(paths, 3);
  int on_walls = 0, direct = 0, ghosts = 0, ghosts_behind = 0;
  for (const RadarPoint& p : frame.points) {
    const Eigen::Vector3d world = pose * Eigen::Vector3d(p.x, p.y, p.z);
    // Distance to the nearest wall face: y = +-1 or x = 5 (inside the corridor).
    const double to_wall =
        std::min({std::abs(std::abs(world.y()) - 1.0), std::abs(world.x() - 5.0)});
    const bool outside = std::abs(world.y()) > 1.15 || world.x() > 5.15;
    if (p.is_ghost) {
      ++ghosts;
      ghosts_behind += outside;
    } else if (p.bounces == 1) {
      ++direct;
      on_walls += to_wall < 0.2;
    }
    EXPECT_LE(std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z), config.sensing_radius_m + 0.05);
  }
  std::printf(
      "corridor: %zu paths, %s; %d direct points (%d within 0.2 m of a wall), %d "
      "ghosts (%d behind the walls)\n",
      paths.size(), frame.ToString().c_str(), direct, on_walls, ghosts, ghosts_behind);
  ASSERT_GE(direct, 3);
  EXPECT_GE(on_walls, direct * 3 / 4);
  EXPECT_GT(ghosts_behind, 0);
}

}  // namespace
}  // namespace millimap
