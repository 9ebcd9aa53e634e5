#pragma once
// The picture of an occupancy map for people (the report's panels): the map's grey levels as
// map_saver writes them (black occupied, white free, grey unknown), scaled up with square
// pixels, under a legend strip with a scale bar (sim/core/legend_strip.h).

#include <opencv2/core.hpp>

#include "sim/core/ros_map.h"

namespace millimap::mapping {

// CV_8UC3; `pixels_per_cell` >= 1 (smaller values are taken as 1).
cv::Mat RenderOccupancyMap(const RosMap& map, int pixels_per_cell);

// The whole number of pixels a cell (1 to 8) that draws `map` at most `max_width` pixels wide,
// so that maps of one size get one scale.
int PixelsPerCellFor(const RosMap& map, int max_width);

}  // namespace millimap::mapping
