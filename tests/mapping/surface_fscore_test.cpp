// Precision, recall and F-score at a tolerance on hand-made maps (mapping/metrics.h), and a map
// scored over a region with padding and resampling (mapping/map_evaluation.h).

#include <gtest/gtest.h>

#include <cmath>

#include "mapping/map_alignment.h"
#include "mapping/map_evaluation.h"
#include "mapping/metrics.h"
#include "mapping/visible_truth.h"
#include "tests/mapping/cell_states.h"

namespace millimap::mapping {
namespace {

using test::F;
using test::O;
using test::U;

// A 20 x 20 room: free inside, a one-cell wall in column `wall_col`, free on both sides.
cv::Mat WallAt(int wall_col, uint8_t elsewhere = F) {
  cv::Mat m(20, 20, CV_8UC1, cv::Scalar(elsewhere));
  m.col(wall_col).setTo(O);
  return m;
}

TEST(SurfaceFScore, WallShiftedOneCellIsAHitAtOneDecimetre) {
  const cv::Mat truth = WallAt(10);
  const cv::Mat map = WallAt(11);
  const SurfaceMetrics m = CompareSurfaces(map, truth, truth, 0.1, {0.1, 0.2});
  ASSERT_EQ(m.fscores.size(), 2u);
  EXPECT_DOUBLE_EQ(m.fscores[0].precision, 1.0);
  EXPECT_DOUBLE_EQ(m.fscores[0].recall, 1.0);
  EXPECT_DOUBLE_EQ(m.fscores[0].fscore, 1.0);
  EXPECT_NEAR(m.chamfer_m, 0.1, 1e-6);
}

TEST(SurfaceFScore, WallShiftedThreeCellsIsAMissAtBothTolerances) {
  const cv::Mat truth = WallAt(10);
  const cv::Mat map = WallAt(13);
  const SurfaceMetrics m = CompareSurfaces(map, truth, truth, 0.1, {0.1, 0.2});
  for (const SurfaceFScore& f : m.fscores) {
    EXPECT_DOUBLE_EQ(f.precision, 0.0) << f.tau_m;
    EXPECT_DOUBLE_EQ(f.recall, 0.0) << f.tau_m;
    EXPECT_DOUBLE_EQ(f.fscore, 0.0) << f.tau_m;
  }
  // Two cells off is within 0.2 m but not 0.1 m.
  const SurfaceMetrics two = CompareSurfaces(WallAt(12), truth, truth, 0.1, {0.1, 0.2});
  EXPECT_DOUBLE_EQ(two.fscores[0].fscore, 0.0);
  EXPECT_DOUBLE_EQ(two.fscores[1].fscore, 1.0);
}

TEST(SurfaceFScore, GhostsCountAgainstPrecisionUnseenWallsNotAgainstRecall) {
  // Truth: walls in columns 5 and 15. The route saw only column 5.
  cv::Mat truth = WallAt(5);
  truth.col(15).setTo(O);
  cv::Mat observed(20, 20, CV_8UC1, cv::Scalar(U));
  observed.col(5).setTo(O);
  // The map has column 5 and a ghost column at 10, far from any wall, inside unknown truth.
  cv::Mat map = WallAt(5, U);
  map.col(10).setTo(O);
  const SurfaceMetrics m = CompareSurfaces(map, truth, observed, 0.1, {0.1});
  EXPECT_DOUBLE_EQ(m.fscores[0].precision, 0.5);  // 20 of 40 occupied cells are near a wall
  EXPECT_DOUBLE_EQ(m.fscores[0].recall, 1.0);     // column 15 was never observed
  EXPECT_NEAR(m.fscores[0].fscore, 2 * 0.5 / 1.5, 1e-12);
  EXPECT_EQ(m.map_occupied, 40);
  EXPECT_EQ(m.observed_surface, 20);
}

TEST(SurfaceFScore, EmptyMapScoresZero) {
  const cv::Mat truth = WallAt(10);
  const cv::Mat empty(20, 20, CV_8UC1, cv::Scalar(F));
  const SurfaceMetrics m = CompareSurfaces(empty, truth, truth, 0.1, {0.1});
  EXPECT_DOUBLE_EQ(m.fscores[0].fscore, 0.0);
  EXPECT_TRUE(std::isinf(m.chamfer_m));
}

RosMap MapOf(const cv::Mat& states, double resolution, double x0, double y0) {
  RosMap map;
  map.image = PixelsOf(states);
  map.resolution = resolution;
  map.origin = Eigen::Vector3d(x0, y0, 0);
  return map;
}

TEST(MapEvaluation, OccupiedCellsOffTheTruthStillCount) {
  // Truth 2 m x 2 m at the origin; the map reaches 1 m further right, with a ghost wall there.
  const RosMap truth = MapOf(WallAt(10), 0.1, 0, 0);
  cv::Mat wide(20, 30, CV_8UC1, cv::Scalar(F));
  wide.col(10).setTo(O);
  wide.col(25).setTo(O);
  const RosMap map = MapOf(wide, 0.1, 0, 0);
  const ObservedRegion region = WholeTruthRegion(truth, cv::Mat(), false, false);
  const MapEvaluation e = EvaluateMap(map, truth, region);
  EXPECT_FALSE(e.resampled);
  EXPECT_EQ(e.surfaces.map_occupied, 40);
  EXPECT_DOUBLE_EQ(e.surfaces.fscores[0].precision, 0.5);
  EXPECT_DOUBLE_EQ(e.surfaces.fscores[0].recall, 1.0);
  EXPECT_DOUBLE_EQ(e.coverage, 1.0);
}

TEST(MapEvaluation, FinerMapIsResampledAndSaysSo) {
  const RosMap truth = MapOf(WallAt(10), 0.1, 0, 0);
  cv::Mat fine(40, 40, CV_8UC1, cv::Scalar(F));
  fine.col(21).setTo(O);  // x in [1.05, 1.10): inside truth column 10
  const RosMap map = MapOf(fine, 0.05, 0, 0);
  const MapEvaluation e =
      EvaluateMap(map, truth, WholeTruthRegion(truth, cv::Mat(), false, false));
  EXPECT_TRUE(e.resampled);
  EXPECT_DOUBLE_EQ(e.map_resolution_m, 0.05);
  EXPECT_DOUBLE_EQ(e.truth_resolution_m, 0.1);
  EXPECT_DOUBLE_EQ(e.FScoreAt(0.1), 1.0);
  EXPECT_DOUBLE_EQ(e.region.iou_occupied, 1.0);
}

}  // namespace
}  // namespace millimap::mapping
