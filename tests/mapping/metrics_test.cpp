#include "mapping/metrics.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cmath>

#include "mapping/map_alignment.h"
#include "sim/core/error.h"
#include "tests/mapping/cell_states.h"

namespace millimap::mapping {
namespace {

using test::F;
using test::O;
using test::U;
using test::States;

TEST(MeanWallThickness, CountsTheShorterRunThroughEachOccupiedCell) {
  // A horizontal wall one cell thick and a vertical one two cells thick, apart.
  const cv::Mat walls = States(5, 6, {O, O, O, O, F, F,  //
                                      F, F, F, F, F, F,  //
                                      F, F, F, F, O, O,  //
                                      F, F, F, F, O, O,  //
                                      U, U, U, U, O, O});
  // Horizontal: 4 cells of 1; vertical: 6 cells, each on a row run of 2 and a column run of 3.
  EXPECT_NEAR(MeanWallThicknessCells(walls), (4 * 1.0 + 6 * 2.0) / 10, 1e-12);
  // A diagonal staircase one cell thick: every cell's runs are 1.
  const cv::Mat diagonal = States(3, 3,
                                  {O, F, F,  //
                                   F, O, F,  //
                                   F, F, O});
  EXPECT_DOUBLE_EQ(MeanWallThicknessCells(diagonal), 1.0);
  // A corner: the cell where the arms meet has runs of 3 and 3.
  const cv::Mat corner = States(3, 3,
                                {O, O, O,  //
                                 O, F, F,  //
                                 O, F, F});
  EXPECT_NEAR(MeanWallThicknessCells(corner), (4 * 1.0 + 3.0) / 5, 1e-12);
  EXPECT_DOUBLE_EQ(MeanWallThicknessCells(States(1, 2, {F, U})), 0.0);
}

TEST(Metrics, HandMadeMaps) {
  const cv::Mat truth = States(3, 4, {O, O, O, O,  //
                                      F, F, F, F,  //
                                      U, U, U, U});
  const cv::Mat pred = States(3, 4, {O, O, F, U,  //
                                     F, O, F, F,  //
                                     O, O, O, O});  // row 2 is unknown in the truth: ignored
  const MapMetrics m = CompareStates(pred, truth, 0.1);
  EXPECT_EQ(m.cells_compared, 8);
  // Occupied: pred {(0,0),(0,1),(1,1)}, truth row 0 (4 cells): 2 shared, union 5 -> 0.4.
  EXPECT_NEAR(m.iou_occupied, 0.4, 1e-12);
  // Free: pred {(0,2),(1,0),(1,2),(1,3)}, truth row 1: 3 shared, union 5 -> 0.6; mIoU 0.5.
  EXPECT_NEAR(m.iou_free, 0.6, 1e-12);
  EXPECT_NEAR(m.miou, 0.5, 1e-12);
  // L1: (0,2) free vs occupied 1, (0,3) unknown 0.5 vs 1, (1,1) occupied vs free 1: 2.5 / 8.
  EXPECT_NEAR(m.l1, 0.3125, 1e-12);
  // A -> B: 0, 0, 1 px (mean 1/3); B -> A: 0, 0, 1, 2 px (mean 3/4).
  // Chamfer = (0.5/3 + 0.5*3/4) px * 0.1 m = 0.0541667 m.
  EXPECT_NEAR(m.chamfer_m, (0.5 / 3 + 0.375) * 0.1, 1e-6);
  // Medians: A -> B {0,0,1} = 0; B -> A {0,0,1,2} = 0.5 px -> 0.05 m.
  EXPECT_NEAR(m.mod_hausdorff_m, 0.05, 1e-6);
}

TEST(Metrics, IdenticalAndEmptyMaps) {
  const cv::Mat truth = States(2, 3, {O, F, F, U, F, O});
  const MapMetrics same = CompareStates(truth, truth, 0.05);
  EXPECT_DOUBLE_EQ(same.iou_occupied, 1.0);
  EXPECT_DOUBLE_EQ(same.miou, 1.0);
  EXPECT_DOUBLE_EQ(same.l1, 0.0);
  EXPECT_DOUBLE_EQ(same.chamfer_m, 0.0);
  const cv::Mat unknown(2, 3, CV_8UC1, cv::Scalar(U));
  const MapMetrics none = CompareStates(unknown, truth, 0.05);
  EXPECT_DOUBLE_EQ(none.iou_occupied, 0.0);
  EXPECT_DOUBLE_EQ(none.l1, 0.5);  // every known cell is 0.5 away
  EXPECT_TRUE(std::isinf(none.chamfer_m));
}

RosMap MapOf(const cv::Mat& states, double resolution, Eigen::Vector3d origin) {
  RosMap map;
  map.image = PixelsOf(states);
  map.resolution = resolution;
  map.origin = origin;
  return map;
}

TEST(MapAlignment, FinerAndShiftedMapsAlignExactly) {
  const cv::Mat truth_states = States(3, 4, {O, O, O, O, F, F, F, F, U, F, O, U});
  const RosMap truth = MapOf(truth_states, 0.1, {1.0, 2.0, 0.0});
  // The same map at 0.05 m: every cell becomes 2 x 2.
  cv::Mat fine;
  cv::resize(truth_states, fine, cv::Size(), 2, 2, cv::INTER_NEAREST);
  const cv::Mat aligned = AlignStates(MapOf(fine, 0.05, truth.origin), truth);
  EXPECT_EQ(cv::countNonZero(aligned != truth_states), 0);
  // The same map on a larger canvas whose origin is 2 cells left and 1 cell below.
  cv::Mat canvas(5, 7, CV_8UC1, cv::Scalar(U));
  truth_states.copyTo(canvas(cv::Rect(2, 1, 4, 3)));  // row 1 from the top = 1 cell above bottom
  const RosMap shifted = MapOf(canvas, 0.1, {0.8, 1.9, 0.0});
  EXPECT_EQ(cv::countNonZero(AlignStates(shifted, truth) != truth_states), 0);
  const MapMetrics m = CompareMaps(shifted, truth);
  EXPECT_DOUBLE_EQ(m.iou_occupied, 1.0);
  EXPECT_DOUBLE_EQ(m.l1, 0.0);
}

TEST(MapAlignment, RotatedFrameAligns) {
  // A 2 x 3 map (rows x cols) whose frame is rotated by +90 deg: its u axis is world +y and its
  // v axis world -x. With origin (0.3, 0, pi/2) its pixel (row r, col c) covers world
  // x in [0.3 - 0.1 (2 - r), 0.3 - 0.1 (1 - r)), y in [0.1 c, 0.1 (c + 1)).
  const cv::Mat rotated_states = States(2, 3, {O, F, F,   // world x in [0.1, 0.2)
                                               F, F, O});  // world x in [0.2, 0.3)
  const RosMap rotated = MapOf(rotated_states, 0.1, {0.3, 0.0, M_PI / 2});
  // The truth frame is axis-aligned at (0.1, 0): 3 rows (y, top = largest) x 2 cols (x).
  const cv::Mat expected = States(3, 2, {F, O,   // y in [0.2, 0.3)
                                         F, F,   // y in [0.1, 0.2)
                                         O, F});  // y in [0, 0.1)
  const RosMap truth = MapOf(expected, 0.1, {0.1, 0.0, 0.0});
  EXPECT_EQ(cv::countNonZero(AlignStates(rotated, truth) != expected), 0);
}

TEST(MapAlignment, RefusesWhatCannotBeAligned) {
  const cv::Mat states = States(2, 2, {O, F, F, O});
  const RosMap truth = MapOf(states, 0.1, {0, 0, 0});
  EXPECT_THROW(AlignStates(MapOf(states, 0.1, {50, 50, 0}), truth), InputError);  // apart
  EXPECT_THROW(AlignStates(MapOf(states, 1.0, {0, 0, 0}), truth), InputError);    // 10x coarser
  RosMap empty;
  EXPECT_THROW(CompareMaps(empty, truth), InputError);
  try {
    AlignStates(MapOf(states, 0.1, {50, 50, 0}), truth, "pred.yaml");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pred.yaml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("overlap"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace millimap::mapping
