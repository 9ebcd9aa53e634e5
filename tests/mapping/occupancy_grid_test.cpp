#include "mapping/occupancy_grid.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <filesystem>

#include "tests/support/test_folder.h"
#include "sim/core/error.h"

namespace millimap::mapping {
namespace {

const double kHit = LogOdds(0.7);     // +0.8473
const double kMiss = LogOdds(0.4);    // -0.4055
const double kMax = LogOdds(0.971);   // +3.511
const double kMin = LogOdds(0.1192);  // -2.000

// Cell centre in world metres at 0.1 m.
Eigen::Vector2d Centre(int x, int y) { return {(x + 0.5) * 0.1, (y + 0.5) * 0.1}; }

TEST(OccupancyGrid, OccupiedWinsOverFreeWithinOneScan) {
  OccupancyGrid grid;
  // Ray A ends in cell (5,0); ray B passes through (5,0) on its way to (9,0). Both leave
  // (1..4, 0) free once, not twice: one miss per cell per scan.
  grid.InsertRays(Centre(0, 0), {Centre(5, 0), Centre(9, 0)});
  EXPECT_NEAR(grid.LogOddsAt({5, 0}), kHit, 1e-6);
  EXPECT_NEAR(grid.LogOddsAt({9, 0}), kHit, 1e-6);
  for (int x = 0; x <= 8; ++x) {
    if (x == 5) continue;
    EXPECT_NEAR(grid.LogOddsAt({x, 0}), kMiss, 1e-6) << x;
  }
  EXPECT_EQ(grid.StateAt({5, 0}), CellState::kOccupied);
  EXPECT_EQ(grid.StateAt({3, 0}), CellState::kFree);
  EXPECT_EQ(grid.StateAt({10, 0}), CellState::kUnknown);
  // A second scan with only ray B: (5,0) now gets a miss, 0.8473 - 0.4055 = 0.4418.
  grid.InsertRays(Centre(0, 0), {Centre(9, 0)});
  EXPECT_NEAR(grid.LogOddsAt({5, 0}), kHit + kMiss, 1e-6);
}

// A wall cell hit by one scan and crossed by the rays of three later ones (points behind it)
// ends free, but its hit stays counted; a scan counts a cell once however many points fall in it.
TEST(OccupancyGrid, CountsTheScansThatHitACellAfterItIsFreed) {
  OccupancyGrid grid;
  grid.InsertRays(Centre(0, 0), {Centre(5, 0), Centre(5, 0)});
  for (int i = 0; i < 3; ++i) grid.InsertRays(Centre(0, 0), {Centre(9, 0)});
  EXPECT_EQ(grid.StateAt({5, 0}), CellState::kFree);
  EXPECT_EQ(grid.HitsAt({5, 0}), 1u);
  EXPECT_EQ(grid.HitsAt({9, 0}), 3u);
  EXPECT_EQ(grid.HitsAt({3, 0}), 0u);
  EXPECT_EQ(grid.HitsAt({100, 100}), 0u);  // off the grid
  // The passes: cell 5 was crossed by the three later scans, cell 3 by all four, cell 9 by none.
  EXPECT_EQ(grid.PassesAt({5, 0}), 3u);
  EXPECT_EQ(grid.PassesAt({3, 0}), 4u);
  EXPECT_EQ(grid.PassesAt({9, 0}), 0u);
  EXPECT_EQ(grid.PassesAt({100, 100}), 0u);
  // HitImage: rows top first, as ToRosMap; HitPixel 255 (1 - 2^(-n/4)).
  const CellBox box{0, 0, 9, 0};
  const cv::Mat image = grid.HitImage(box);
  ASSERT_EQ(image.size(), cv::Size(10, 1));
  EXPECT_EQ(image.at<uint8_t>(0, 5), HitPixel(1));
  EXPECT_EQ(image.at<uint8_t>(0, 9), HitPixel(3));
  EXPECT_EQ(image.at<uint8_t>(0, 3), 0);
  EXPECT_EQ(HitPixel(0), 0);
  EXPECT_EQ(HitPixel(1), 41);    // 255 (1 - 2^-0.25) = 40.6
  EXPECT_EQ(HitPixel(4), 128);   // 127.5
  EXPECT_EQ(HitPixel(16), 239);  // 239.1
  EXPECT_EQ(HitPixel(1000), 255);
}

TEST(OccupancyGrid, Clamps) {
  OccupancyGrid grid;
  for (int i = 0; i < 10; ++i) grid.InsertRays(Centre(0, 0), {Centre(4, 0)});
  // 10 hits would be 8.47 and 10 misses -4.05: both clamp.
  EXPECT_NEAR(grid.LogOddsAt({4, 0}), kMax, 1e-5);
  EXPECT_NEAR(grid.LogOddsAt({2, 0}), kMin, 1e-5);
  // Back from the clamp: one miss takes 3.511 to 3.106, not from 8.47.
  grid.InsertRays(Centre(0, 0), {Centre(6, 0)});
  EXPECT_NEAR(grid.LogOddsAt({4, 0}), kMax + kMiss, 1e-5);
}

TEST(OccupancyGrid, MaxRangeRayOnlyClears) {
  OccupancyGrid grid;
  grid.InsertRays(Centre(0, 0), {Centre(5, 0), Centre(0, 6)}, {1, 0});
  for (int x = 0; x <= 5; ++x) EXPECT_NEAR(grid.LogOddsAt({x, 0}), kMiss, 1e-6) << x;
  EXPECT_NEAR(grid.LogOddsAt({0, 6}), kHit, 1e-6);
  // Through InsertScan: a 3 m ray with max_range 1 m is cut at 1 m and clears cells 0..10.
  OccupancyGridOptions options;
  options.max_range = 1.0;
  OccupancyGrid cut(options);
  cut.InsertScan(PlanarPose(0.05, 0.05, 0.0), {Eigen::Vector3f(3.0f, 0, 0)});
  EXPECT_EQ(cut.StateAt({9, 0}), CellState::kFree);
  EXPECT_EQ(cut.StateAt({10, 0}), CellState::kFree);  // the cut point 1.05 m lies in cell 10
  EXPECT_EQ(cut.StateAt({11, 0}), CellState::kUnknown);
  EXPECT_EQ(cut.StateAt({30, 0}), CellState::kUnknown);
}

TEST(OccupancyGrid, HeightSliceAndSensingRadius) {
  OccupancyGridOptions options;
  options.z_min = 0.1;
  options.z_max = 1.0;
  options.sensing_radius = 6.0;
  OccupancyGrid grid(options);
  // Sensor at z = 0.5 heading +y (yaw 90 deg): sensor x becomes world y.
  grid.InsertScan(PlanarPose(0.05, 0.05, M_PI / 2, 0.5),
                  {Eigen::Vector3f(2.0f, 0, 0),     // world (0.05, 2.05, 0.5): kept
                   Eigen::Vector3f(0, -1.0f, 0.8f),  // world (1.05, 0.05, 1.3): above the slice
                   Eigen::Vector3f(0, 7.0f, 0)});    // 7 m away: beyond the sensing radius
  EXPECT_EQ(grid.StateAt({0, 20}), CellState::kOccupied);
  EXPECT_EQ(grid.StateAt({10, 0}), CellState::kUnknown);
  EXPECT_EQ(grid.StateAt({5, 0}), CellState::kUnknown);
  EXPECT_EQ(grid.StateAt({-70, 0}), CellState::kUnknown);
  EXPECT_EQ(grid.StateAt({-30, 0}), CellState::kUnknown);
}

TEST(OccupancyGrid, GrowsWithoutLosingCells) {
  OccupancyGrid grid;
  grid.InsertRays(Centre(0, 0), {Centre(3, 0)});
  grid.InsertRays(Centre(-500, 400), {Centre(-503, 400)});
  grid.InsertRays(Centre(800, -900), {Centre(800, -903)});
  EXPECT_NEAR(grid.LogOddsAt({3, 0}), kHit, 1e-6);
  EXPECT_NEAR(grid.LogOddsAt({1, 0}), kMiss, 1e-6);
  EXPECT_NEAR(grid.LogOddsAt({-503, 400}), kHit, 1e-6);
  EXPECT_NEAR(grid.LogOddsAt({800, -903}), kHit, 1e-6);
  const CellBox box = grid.ObservedBox();
  EXPECT_EQ(box.min_x, -503);
  EXPECT_EQ(box.max_x, 800);
  EXPECT_EQ(box.min_y, -903);
  EXPECT_EQ(box.max_y, 400);
}

TEST(OccupancyGrid, ExportsMapServerPixelsTopRowFirst) {
  OccupancyGrid grid;
  grid.InsertRays(Centre(0, 0), {Centre(0, 2)});  // column x = 0, y = 0 (free) .. 2 (hit)
  const RosMap map = grid.ToRosMap();
  ASSERT_EQ(map.image.rows, 3);
  ASSERT_EQ(map.image.cols, 1);
  EXPECT_EQ(map.image.at<uint8_t>(0, 0), kOccupiedPixel);  // row 0: largest y
  EXPECT_EQ(map.image.at<uint8_t>(2, 0), kFreePixel);
  EXPECT_NEAR(map.origin.x(), 0.0, 1e-12);
  EXPECT_NEAR(map.origin.y(), 0.0, 1e-12);
  const RosMap wide = grid.ToRosMap(CellBox{-1, 0, 1, 2});
  EXPECT_EQ(wide.image.at<uint8_t>(0, 0), kUnknownPixel);
  EXPECT_NEAR(wide.origin.x(), -0.1, 1e-12);
}

TEST(OccupancyGrid, SavesThePngOfItsMap) {
  OccupancyGrid grid;
  grid.InsertRays(Centre(0, 0), {Centre(4, 3), Centre(-2, 5)}, {0, 1});
  const std::string path = testing::TestFolder() + "/grid.png";
  grid.SavePng(path);
  const cv::Mat back = cv::imread(path, cv::IMREAD_UNCHANGED);
  std::filesystem::remove(path);
  const RosMap map = grid.ToRosMap();
  ASSERT_EQ(back.size(), map.image.size());
  EXPECT_EQ(cv::countNonZero(back != map.image), 0);
  EXPECT_THROW(OccupancyGrid().SavePng(path), InputError);  // nothing inserted
}

TEST(OccupancyGrid, RejectsBadOptions) {
  OccupancyGridOptions options;
  options.resolution = 0;
  std::string error;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_EQ(error.rfind("resolution", 0), 0u) << error;
  EXPECT_THROW(OccupancyGrid{options}, InputError);
}

}  // namespace
}  // namespace millimap::mapping
