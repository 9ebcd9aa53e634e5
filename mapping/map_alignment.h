#pragma once
// Bringing maps onto one grid before they are compared or combined: a map's cell states
// resampled onto another map's grid (its resolution, origin, yaw and size).

#include <opencv2/core.hpp>

#include <string>

#include "sim/core/ros_map.h"

namespace millimap::mapping {

// The CellState of every pixel of `map` (CV_8UC1 holding CellState values), read with the map's
// own thresholds as map_server reads them. Throws InputError naming `name` when the image is
// empty or not 8-bit single-channel.
cv::Mat StatesOf(const RosMap& map, const std::string& name = "map");

// map_saver pixels for a raster of CellState values.
cv::Mat PixelsOf(const cv::Mat& states);

// True when `a` and `b` have the same image size, resolution, origin and yaw (to 1e-9).
bool SameGrid(const RosMap& a, const RosMap& b);

// The states of `map` resampled onto the grid of `reference`: each reference cell is sampled
// at n x n points, n = ceil(reference resolution / map resolution), and becomes occupied if any
// sample is occupied, else free if any is free, else unknown (also off the map). Handles any
// offset and yaw between the frames. Throws InputError naming `name` when the maps do not
// overlap, or when the resolutions differ by more than 4x (too coarse a map cannot be compared
// cell by cell; resample it first).
cv::Mat AlignStates(const RosMap& map, const RosMap& reference, const std::string& name = "map");

}  // namespace millimap::mapping
