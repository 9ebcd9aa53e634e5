#pragma once
// The ROS map_server map format, shared by every layer (scene import, ground truth, mapping).
// Cell values and thresholds of ROS map_server maps (FACTS.md section 5): map_saver writes
// 0 for occupied, 254 for free and 205 for unknown; loading maps a pixel p to
// occ = (255 - p) / 255 (or p / 255 with negate), occupied above occupied_thresh, free below
// free_thresh, unknown in between.

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <cstdint>
#include <string>

namespace millimap {

enum class CellState : uint8_t { kFree = 0, kOccupied = 1, kUnknown = 2 };

constexpr uint8_t kOccupiedPixel = 0;
constexpr uint8_t kFreePixel = 254;
constexpr uint8_t kUnknownPixel = 205;
constexpr double kDefaultOccupiedThresh = 0.65;
constexpr double kDefaultFreeThresh = 0.196;

struct MapThresholds {
  double occupied_thresh = kDefaultOccupiedThresh;  // occ above this is occupied
  double free_thresh = kDefaultFreeThresh;          // occ below this is free
  bool negate = false;                              // true: occ = p / 255
};

// map_server's trinary reading of one pixel.
CellState ClassifyPixel(uint8_t pixel, const MapThresholds& thresholds = {});

// map_saver's pixel for a state.
uint8_t PixelFor(CellState state);

// A map as map_server holds it: the image (row 0 = top = largest y) plus its YAML keys.
struct RosMap {
  cv::Mat image;                        // CV_8UC1
  double resolution = 0.05;             // m per pixel
  Eigen::Vector3d origin{0, 0, 0};      // x, y, yaw of the lower-left pixel's corner
  MapThresholds thresholds;
  std::string mode = "trinary";         // trinary, scale or raw
};

}  // namespace millimap
