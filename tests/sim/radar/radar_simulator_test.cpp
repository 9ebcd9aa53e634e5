#include "sim/radar/radar_simulator.h"

#include <gtest/gtest.h>

#include "tests/sim/radar/corridor_fixture.h"

namespace millimap {
namespace {

// Distance from p to the solid box [lo, hi] (0 inside).
double BoxDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  return (lo - p).cwiseMax(p - hi).cwiseMax(0.0).norm();
}

TEST(RadarSimulator, GhostLabelIsDistanceToTheNearestSurface) {
  // The corridor of radar_scene_frame_test: every point within 0.2 m of a wall is not a ghost,
  // every other point is, whatever its path's bounce count.
  const auto scene = EmbreeScene::Create(testing::CorridorMesh());
  const ConstructionLibrary library = testing::RoughConcreteLibrary();
  RadarSimulatorOptions options;
  options.tracer.beam.spacing_deg = 1.0;
  const RadarSimulator radar(*scene, library, RadarConfig{}, options);
  const Eigen::Isometry3d pose = testing::CorridorRadarPose();
  RadarTiming timing;
  const RadarDetections frame = radar.Simulate(pose, Eigen::Vector3d::Zero(), 3, &timing);
  ASSERT_FALSE(frame.points.empty());
  int ghosts = 0;
  for (const RadarPoint& p : frame.points) {
    const Eigen::Vector3d w = pose * Eigen::Vector3d(p.x, p.y, p.z);
    // Distance to the nearest of the three axis-aligned boxes, by hand.
    const double nearest = std::min({BoxDistance(w, {-1, 1, -1}, {9, 1.2, 2}),
                                     BoxDistance(w, {-1, -1.2, -1}, {9, -1, 2}),
                                     BoxDistance(w, {5, -1.2, -1}, {5.2, 1.2, 2})});
    if (nearest > 0.25) {
      EXPECT_TRUE(p.is_ghost) << p.ToString();
    }
    if (nearest < 0.15) {
      EXPECT_FALSE(p.is_ghost) << p.ToString();
    }
    ghosts += p.is_ghost;
  }
  EXPECT_GT(ghosts, 0);
  EXPECT_EQ(timing.frames, 1u);
  EXPECT_GT(timing.paths, 0u);
}

TEST(RadarSimulator, SameSeedSameFrame) {
  TriangleMesh mesh;
  AddBox({3, -2, -1}, {3.2f, 2, 2}, "rough_concrete", "wall", SemanticClass::kWall, &mesh);
  const auto scene = EmbreeScene::Create(mesh);
  ConstructionLibrary library;
  library.Add({"rough_concrete", SemanticClass::kWall, {{"concrete", 0.2}}, {}, 0.001});
  const RadarSimulator radar(*scene, library, RadarConfig{}, RadarSimulatorOptions{});
  const auto a = radar.Simulate(Eigen::Isometry3d::Identity(), Eigen::Vector3d::Zero(), 11);
  const auto b = radar.Simulate(Eigen::Isometry3d::Identity(), Eigen::Vector3d::Zero(), 11);
  EXPECT_EQ(a.ToFrame(0), b.ToFrame(0));
}

}  // namespace
}  // namespace millimap
