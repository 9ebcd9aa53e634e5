#pragma once
// The part of a true map that a range sensor can see: the faces of the solids, not their
// inside. A floor-plan raster marks every cell a wall covers (a 0.3 m outer wall is three or
// four 0.1 m cells), but a lidar or a radar only ever returns from the surface facing it, so a
// thick wall seen from one side can never score above about a third of its cells. Comparing a
// sensor map against the visible surface instead keeps what the sensor could have measured:
// an occupied truth cell stays occupied when one of its 8 neighbours is free, and becomes
// unknown (excluded, like every cell unknown in the truth; mapping/metrics.h) otherwise.

#include <opencv2/core.hpp>

#include "sim/core/ros_map.h"

namespace millimap::mapping {

// `truth_states`: CV_8UC1 of CellState values. Returns a copy in which the occupied cells with no
// free 8-neighbour (the inside of solids; cells off the raster count as not free) are unknown.
cv::Mat VisibleSurfaceStates(const cv::Mat& truth_states);

// The same on a map: the image is re-read with the map's thresholds and written as map_saver
// pixels (0 / 254 / 205), with the map's grid.
RosMap VisibleSurfaceTruth(const RosMap& truth);

}  // namespace millimap::mapping
