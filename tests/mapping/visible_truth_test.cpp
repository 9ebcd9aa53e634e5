#include "mapping/visible_truth.h"

#include <gtest/gtest.h>

#include "mapping/map_alignment.h"
#include "mapping/metrics.h"
#include "tests/mapping/cell_states.h"

namespace millimap::mapping {
namespace {

using test::F;
using test::O;
using test::U;
using test::States;

TEST(VisibleTruth, KeepsOnlyTheFacesOfAThickWall) {
  // A wall 3 cells thick (columns 1..3) between free space (column 0) and the outside
  // (unknown, column 4): only column 1 faces free space. Row 0's corner cell (0, 1) touches
  // the free cell (1, 0) diagonally and stays; the unknown and free cells are unchanged.
  const cv::Mat truth = States(3, 5, {O, O, O, O, U,  //
                                      F, O, O, O, U,  //
                                      F, O, O, O, U});
  const cv::Mat expected = States(3, 5, {O, O, U, U, U,  //
                                         F, O, U, U, U,  //
                                         F, O, U, U, U});
  const cv::Mat visible = VisibleSurfaceStates(truth);
  EXPECT_EQ(cv::countNonZero(visible != expected), 0);
}

TEST(VisibleTruth, SolidWithoutFreeSpaceVanishes) {
  const cv::Mat truth = States(2, 2, {O, O, O, O});
  EXPECT_EQ(cv::countNonZero(VisibleSurfaceStates(truth) == O), 0);
}

TEST(VisibleTruth, CompareMapsCountsTheFacesOnly) {
  // Truth: free column 0, a wall of columns 1..3. A sensor map sees column 1 only.
  RosMap truth, seen;
  truth.resolution = seen.resolution = 0.1;
  truth.image = PixelsOf(States(2, 4, {F, O, O, O, F, O, O, O}));
  seen.image = PixelsOf(States(2, 4, {F, O, U, U, F, O, U, U}));
  // All truth cells: 2 shared of 6 occupied -> IoU 1/3; the visible surface: 2 of 2 -> 1.
  EXPECT_NEAR(CompareMaps(seen, truth).iou_occupied, 1.0 / 3, 1e-12);
  EXPECT_NEAR(CompareMaps(seen, truth, TruthCells::kVisibleSurface).iou_occupied, 1.0, 1e-12);
  EXPECT_EQ(VisibleSurfaceTruth(truth).Cell(2, 0), CellState::kUnknown);
}

}  // namespace
}  // namespace millimap::mapping

namespace millimap::mapping {
namespace {

using test::F;
using test::O;

// A room of 12 x 21 cells of 0.1 m (origin at 0, 0): outer walls on the border and a partition
// in column 10 that closes the left half (columns 1..9) off from the right (11..19).
RosMap PartitionedRoom() {
  cv::Mat states(12, 21, CV_8UC1, cv::Scalar(F));
  states.row(0).setTo(O);
  states.row(11).setTo(O);
  states.col(0).setTo(O);
  states.col(20).setTo(O);
  states.col(10).setTo(O);
  RosMap room;
  room.image = PixelsOf(states);
  room.resolution = 0.1;
  return room;
}

cv::Mat PartitionGlass(const RosMap& room) {
  cv::Mat glass(room.image.size(), CV_8UC1, cv::Scalar(0));
  glass(cv::Rect(10, 1, 1, 10)).setTo(255);
  return glass;
}

SensorView AllRound(bool through_glass) {
  SensorView view;
  view.max_range_m = 5;
  view.half_fov_rad = 3.14159265358979323846;
  view.sees_through_glass = through_glass;
  return view;
}

// The route: three poses in the middle of the left half.
const std::vector<Pose2> kRoute = {{0.45, 0.6, 0}, {0.55, 0.6, 0}, {0.65, 0.6, 0}};

int SeenIn(const ObservedRegion& region, const cv::Rect& cells) {
  return cv::countNonZero(region.states(cells) == O);
}

TEST(ObservedRegion, KnownRoomAndRoute) {
  const RosMap room = PartitionedRoom();
  const ObservedRegion region = ComputeObservedRegion(room, cv::Mat(), kRoute, AllRound(false));
  // Every face of the left half: its stretch of the top and bottom walls (9 + 9 cells), the
  // left wall (10) and the partition (10); nothing of the right half; no corner cell.
  EXPECT_EQ(SeenIn(region, cv::Rect(1, 0, 9, 1)), 9);
  EXPECT_EQ(SeenIn(region, cv::Rect(1, 11, 9, 1)), 9);
  EXPECT_EQ(SeenIn(region, cv::Rect(0, 1, 1, 10)), 10);
  EXPECT_EQ(SeenIn(region, cv::Rect(10, 1, 1, 10)), 10);
  EXPECT_EQ(SeenIn(region, cv::Rect(11, 0, 10, 12)), 0);
  EXPECT_EQ(region.seen_surface, 38);
  // The room's faces: the left half's 38 and the right half's 28 (its side of the partition is
  // the same cells).
  EXPECT_EQ(region.all_surface, 66);
  EXPECT_NEAR(region.Coverage(), 38.0 / 66.0, 1e-12);
  // The left half's free cells were crossed, the right half's not.
  EXPECT_EQ(cv::countNonZero(region.states(cv::Rect(1, 1, 9, 10)) == F), 90);
  EXPECT_EQ(cv::countNonZero(region.states(cv::Rect(11, 1, 9, 10)) == F), 0);
  // The poses lie a cell (0.1 m) apart: each is cast.
  EXPECT_EQ(region.poses_cast, 3u);
}

TEST(ObservedRegion, LidarSeesThroughGlassRadarDoesNot) {
  const RosMap room = PartitionedRoom();
  const cv::Mat glass = PartitionGlass(room);
  const ObservedRegion lidar = ComputeObservedRegion(room, glass, kRoute, AllRound(true));
  // Through the pane, but the pane itself is no surface to see.
  EXPECT_EQ(SeenIn(lidar, cv::Rect(10, 1, 1, 10)), 0);
  EXPECT_EQ(SeenIn(lidar, cv::Rect(20, 1, 1, 10)), 10);
  // Both halves' 28 faces each, and the two cells of the outer wall at the pane's ends (rows 0
  // and 11 of column 10), seen along the pane.
  EXPECT_EQ(lidar.seen_surface, 58);
  EXPECT_EQ(lidar.all_surface, 58);
  const ObservedRegion radar = ComputeObservedRegion(room, glass, kRoute, AllRound(false));
  EXPECT_EQ(SeenIn(radar, cv::Rect(10, 1, 1, 10)), 10);
  EXPECT_EQ(SeenIn(radar, cv::Rect(11, 0, 10, 12)), 0);
  EXPECT_EQ(radar.seen_surface, 38);
}

TEST(ObservedRegion, RangeAndFieldOfViewLimitWhatIsSeen) {
  const RosMap room = PartitionedRoom();
  SensorView near = AllRound(false);
  near.max_range_m = 0.3;  // every wall face is at least 0.35 m from the route
  EXPECT_EQ(ComputeObservedRegion(room, cv::Mat(), kRoute, near).seen_surface, 0);
  SensorView ahead = AllRound(false);
  ahead.half_fov_rad = 0.5;  // about +-29 degrees about +x
  const ObservedRegion seen = ComputeObservedRegion(room, cv::Mat(), kRoute, ahead);
  EXPECT_EQ(SeenIn(seen, cv::Rect(0, 1, 1, 10)), 0);  // the wall behind
  EXPECT_GT(SeenIn(seen, cv::Rect(10, 1, 1, 10)), 4);  // the partition ahead
  EXPECT_EQ(SeenIn(seen, cv::Rect(1, 0, 9, 1)), 0);   // the walls beside, beyond the sector
}

TEST(ObservedRegion, SameResultOnAnyThreadCount) {
  const RosMap room = PartitionedRoom();
  std::vector<Pose2> route;
  for (int i = 0; i < 40; ++i) route.push_back({0.2 + 0.015 * i, 0.3 + 0.012 * i, 0.1 * i});
  const ObservedRegion one = ComputeObservedRegion(room, cv::Mat(), route, AllRound(false), 1);
  const ObservedRegion two = ComputeObservedRegion(room, cv::Mat(), route, AllRound(false), 2);
  EXPECT_EQ(cv::countNonZero(one.states != two.states), 0);
}

}  // namespace
}  // namespace millimap::mapping
