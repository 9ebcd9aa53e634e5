#include "sim/core/ros_map.h"

#include <cmath>
#include <sstream>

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

Eigen::Vector2d RosMap::PixelCenter(int col, int row) const {
  // In the map's own frame the lower-left corner of the image is (0, 0) and rows count down.
  const Eigen::Vector2d local((col + 0.5) * resolution, (image.rows - row - 0.5) * resolution);
  return origin.head<2>() + Eigen::Rotation2Dd(origin.z()) * local;
}

Eigen::Vector2i RosMap::WorldToPixel(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d local = Eigen::Rotation2Dd(-origin.z()) * (p - origin.head<2>());
  const int col = static_cast<int>(std::floor(local.x() / resolution));
  const int row_from_bottom = static_cast<int>(std::floor(local.y() / resolution));
  return {col, image.rows - 1 - row_from_bottom};
}

bool RosMap::Contains(const Eigen::Vector2i& pixel) const {
  return pixel.x() >= 0 && pixel.y() >= 0 && pixel.x() < image.cols && pixel.y() < image.rows;
}

CellState RosMap::Cell(int col, int row) const {
  return ClassifyPixel(image.at<uint8_t>(row, col), thresholds);
}

std::string RosMap::ToString() const {
  std::ostringstream s;
  s << "RosMap " << image.cols << " x " << image.rows << " px, " << resolution << " m/px, origin ("
    << origin.x() << ", " << origin.y() << ", " << origin.z() << "), mode " << mode;
  return s.str();
}

}  // namespace millimap
