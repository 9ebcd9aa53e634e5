#pragma once
// A synthetic box room for tests and benchmarks of the mapping: an empty rectangular room seen
// by a planar 2-D lidar, with ranges computed analytically (ray against the four inner faces),
// and its true three-state raster.

#include <Eigen/Geometry>

#include <string>
#include <vector>

#include "mapping/occupancy_grid.h"
#include "sim/core/ros_map.h"

namespace millimap::mapping {

struct BoxRoom {
  // Inner faces of the walls, m. The defaults make a 19.9 m square room whose faces lie in the
  // middle of 0.1 m cells, so no hit falls on a cell boundary.
  double min_x = -9.95;
  double min_y = -9.95;
  double max_x = 9.95;
  double max_y = 9.95;
  std::string ToString() const;
};

// Distance from `origin` (inside the room) along the heading `angle` (rad) to the first face.
double BoxRoomRange(const BoxRoom& room, const Eigen::Vector2d& origin, double angle);

// A planar scan from `sensor_pose` (its x-y plane is the scan plane): `rays` beams evenly over
// 360 degrees; a beam longer than `max_range` m returns its max-range point, flagged.
Scan SimulateBoxRoomScan(const BoxRoom& room, const Eigen::Isometry3d& sensor_pose, int rays,
                         double max_range);

// `count` sensor poses, evenly spaced along a rectangular loop `inset` m inside the faces,
// heading along the loop, at height `z` m.
std::vector<Eigen::Isometry3d> BoxRoomLoop(const BoxRoom& room, int count, double inset,
                                           double z = 0);

// The room as map_server would hold it at `resolution`: cells that a face passes through are
// occupied, cells inside the faces free, the rest (a margin of `margin` cells) unknown.
RosMap BoxRoomRaster(const BoxRoom& room, double resolution, int margin = 5);

}  // namespace millimap::mapping
