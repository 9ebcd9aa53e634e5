#include "sim/radar/radar_simulator.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/sim/radar/corridor_fixture.h"

namespace millimap {
namespace {

// Distance from p to the solid box [lo, hi] (0 inside).
double BoxDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  return (lo - p).cwiseMax(p - hi).cwiseMax(0.0).norm();
}

TEST(RadarSimulator, GeometricGhostLabelIsTheDistanceToTheWallsAndTheLineOfSight) {
  // The corridor of radar_scene_frame_test (concrete walls only, all vertical and opaque): every
  // point within 0.15 m of a wall's face is not a geometric ghost, every point 0.25 m or more from
  // every wall is, whatever its path's bounce count; the path label is a separate matter.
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
    // Inside the corridor (the line of sight crosses no wall): |y| < 1 and x < 5.
    const bool inside = std::abs(w.y()) < 1.0 && w.x() < 5.0;
    if (nearest > 0.25) {
      EXPECT_TRUE(p.is_geometric_ghost) << p.ToString();
    }
    if (nearest < 0.15 && inside) {
      EXPECT_FALSE(p.is_geometric_ghost) << p.ToString();
    }
    ghosts += p.is_geometric_ghost;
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

TEST(RadarSimulator, PathsBelowTheSnrFloorAreDroppedAndTheirDetectionsKept) {
  const auto scene = EmbreeScene::Create(testing::CorridorMesh());
  const ConstructionLibrary library = testing::RoughConcreteLibrary();
  RadarSimulatorOptions all, floored;
  all.min_path_snr_db = -1000;
  floored.min_path_snr_db = -30;
  const RadarSimulator keep_all(*scene, library, RadarConfig{}, all);
  const RadarSimulator radar(*scene, library, RadarConfig{}, floored);
  // Two boresight returns at known SNR: 10 dB above and 10 dB below the -30 dB floor.
  const RadarSignalChain& chain = radar.chain();
  RadarPath unit;
  unit.gain = 1;
  unit.length_m = 6;  // 3 m: in the IF pass band, above the high-pass corners
  unit.departure = unit.arrival = Eigen::Vector3d::UnitX();
  const double unit_snr = chain.CellSnr(unit);
  std::vector<RadarPath> paths(2, unit);
  paths[0].gain = std::sqrt(1e-2 / unit_snr);
  paths[1].gain = std::sqrt(1e-4 / unit_snr);
  radar.DropWeakPaths(&paths);
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_NEAR(10 * std::log10(chain.CellSnr(paths[0])), -20, 1e-9);

  // In the corridor the floor drops paths, in the tracer and after it, and the points stay but
  // for the odd one at the CFAR threshold, which the dropped returns nudge.
  const Eigen::Isometry3d pose = testing::CorridorRadarPose();
  RadarTiming t_all, t_floored;
  const RadarDetections a = keep_all.Simulate(pose, Eigen::Vector3d::Zero(), 3, &t_all);
  const RadarDetections b = radar.Simulate(pose, Eigen::Vector3d::Zero(), 3, &t_floored);
  EXPECT_LT(t_floored.paths, t_all.paths);
  auto matched = [](const RadarDetections& x, const RadarDetections& y) {
    size_t n = 0;
    for (const RadarPoint& p : x.points) {
      for (const RadarPoint& q : y.points) {
        if (std::abs(p.x - q.x) + std::abs(p.y - q.y) + std::abs(p.z - q.z) < 0.01f) {
          ++n;
          break;
        }
      }
    }
    return n;
  };
  ASSERT_GT(a.points.size(), 20u);
  EXPECT_GE(matched(a, b), a.points.size() * 95 / 100);
  EXPECT_GE(matched(b, a), b.points.size() * 95 / 100);
}

// The tracer applies DropWeakPaths' SNR test to each diffuse return as it forms it, and skips
// its shadow ray: what survives DropWeakPaths is the same, path for path, as from a trace without
// that test, and the trace itself keeps fewer returns.
TEST(RadarSimulator, TheTracersSnrTestKeepsWhatDropWeakPathsKeeps) {
  const auto scene = EmbreeScene::Create(testing::CorridorMesh());
  const ConstructionLibrary library = testing::RoughConcreteLibrary();
  const RadarSimulator radar(*scene, library, RadarConfig{}, RadarSimulatorOptions{});
  PathTracerOptions untested = radar.tracer().options();
  ASSERT_TRUE(static_cast<bool>(untested.keep_return));
  untested.keep_return = nullptr;
  const RadarPathTracer plain(*scene, library, RadarConfig{}.CenterFrequencyHz(), untested);
  const Eigen::Isometry3d pose = testing::CorridorRadarPose();
  const Eigen::Vector3d velocity(0.5, 0, 0);
  std::vector<RadarPath> tested = radar.tracer().Trace(pose, velocity);
  std::vector<RadarPath> all = plain.Trace(pose, velocity);
  EXPECT_LT(tested.size(), all.size());
  radar.DropWeakPaths(&tested);
  radar.DropWeakPaths(&all);
  ASSERT_GT(all.size(), 10u);
  ASSERT_EQ(tested.size(), all.size());
  for (size_t i = 0; i < all.size(); ++i) {
    EXPECT_EQ(tested[i].length_m, all[i].length_m) << i;
    EXPECT_EQ(tested[i].gain, all[i].gain) << i;
    EXPECT_EQ(tested[i].arrival, all[i].arrival) << i;
  }
}

}  // namespace
}  // namespace millimap
