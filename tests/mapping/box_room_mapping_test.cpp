// End to end on an analytic room: simulated planar lidar scans of a box room, mapped with the
// true poses, against the room's raster.

#include <gtest/gtest.h>

#include "mapping/map_alignment.h"
#include "mapping/metrics.h"
#include "mapping/occupancy_grid.h"
#include "tools/fixtures/box_room.h"

namespace millimap::mapping {
namespace {

TEST(BoxRoomMapping, LidarScansWithTruePosesReachIoU) {
  const fixtures::BoxRoom room;
  OccupancyGridOptions options;
  options.max_range = 30.0;
  OccupancyGrid grid(options);
  for (const Eigen::Isometry3d& pose : fixtures::BoxRoomLoop(room, 40, 3.0, 0.3)) {
    grid.InsertScan(fixtures::SimulateBoxRoomScan(room, pose, 1800, options.max_range));
  }
  const RosMap truth = fixtures::BoxRoomRaster(room, 0.1);
  const MapMetrics m = CompareMaps(grid.ToRosMap(), truth);
  EXPECT_GE(m.iou_occupied, 0.9) << m.ToString();
  EXPECT_GE(m.miou, 0.9) << m.ToString();
  EXPECT_LT(m.chamfer_m, 0.05) << m.ToString();
}

TEST(BoxRoomMapping, ShortMaxRangeLeavesWallsUnseen) {
  // With 2 m max range from a loop 3 m inside the faces, no beam reaches a wall: no occupied
  // cells, every cell seen is free.
  const fixtures::BoxRoom room;
  OccupancyGridOptions options;
  options.max_range = 2.0;
  OccupancyGrid grid(options);
  for (const Eigen::Isometry3d& pose : fixtures::BoxRoomLoop(room, 20, 3.0)) {
    grid.InsertScan(fixtures::SimulateBoxRoomScan(room, pose, 360, options.max_range));
  }
  const MapMetrics m = CompareMaps(grid.ToRosMap(), fixtures::BoxRoomRaster(room, 0.1));
  EXPECT_EQ(m.predicted_occupied, 0);
  EXPECT_DOUBLE_EQ(m.iou_occupied, 0.0);
}

TEST(BoxRoom, RangeIsAnalytic) {
  const fixtures::BoxRoom room;  // faces at +-9.95 m
  EXPECT_NEAR(fixtures::BoxRoomRange(room, {0, 0}, 0.0), 9.95, 1e-12);
  EXPECT_NEAR(fixtures::BoxRoomRange(room, {1, 2}, M_PI / 2), 7.95, 1e-12);
  EXPECT_NEAR(fixtures::BoxRoomRange(room, {0, 0}, M_PI / 4), 9.95 * std::sqrt(2.0), 1e-9);
}

}  // namespace
}  // namespace millimap::mapping
