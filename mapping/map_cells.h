#pragma once
// Cell values and thresholds of ROS map_server maps (FACTS.md section 5): map_saver writes
// 0 for occupied, 254 for free and 205 for unknown; loading maps a pixel p to
// occ = (255 - p) / 255 (or p / 255 with negate), occupied above occupied_thresh, free below
// free_thresh, unknown in between.

#include <cstdint>

namespace millimap::mapping {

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

}  // namespace millimap::mapping
