#include "sim/core/ros_map.h"

namespace millimap {

CellState ClassifyPixel(uint8_t pixel, const MapThresholds& thresholds) {
  const double occ = thresholds.negate ? pixel / 255.0 : (255.0 - pixel) / 255.0;
  if (occ > thresholds.occupied_thresh) return CellState::kOccupied;
  if (occ < thresholds.free_thresh) return CellState::kFree;
  return CellState::kUnknown;
}

uint8_t PixelFor(CellState state) {
  switch (state) {
    case CellState::kFree: return kFreePixel;
    case CellState::kOccupied: return kOccupiedPixel;
    case CellState::kUnknown: break;
  }
  return kUnknownPixel;
}

}  // namespace millimap
