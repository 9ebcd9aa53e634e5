#pragma once
// Hand-drawn RosMaps for the trajectory tests, and a brute-force clearance check.

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "sim/core/ros_map.h"
#include "sim/trajectory/trajectory.h"

namespace millimap::testing_util {

struct Rect {
  double x0, y0, x1, y1;  // m
  bool Contains(double x, double y, double inset = 0) const {
    return x >= x0 + inset && x <= x1 - inset && y >= y0 + inset && y <= y1 - inset;
  }
};

// Paints world rectangle `r` with `pixel` (row 0 = top = largest y, origin at (0, 0)).
inline void Paint(RosMap& map, const Rect& r, uint8_t pixel) {
  for (int row = 0; row < map.image.rows; ++row) {
    for (int col = 0; col < map.image.cols; ++col) {
      const double x = (col + 0.5) * map.resolution;
      const double y = (map.image.rows - row - 0.5) * map.resolution;
      if (r.Contains(x, y)) map.image.at<uint8_t>(row, col) = pixel;
    }
  }
}

// 14 m x 9 m at 5 cm: a corridor along the bottom (y 0.5..2.5) and three rooms above it
// (y 2.7..8.5), each with a 1 m door from the corridor; walls 0.2 m thick; outside occupied.
struct OfficeMap {
  RosMap map;
  Rect corridor{0.5, 0.5, 13.5, 2.5};
  std::vector<Rect> rooms{{0.5, 2.7, 4.4, 8.5}, {4.6, 2.7, 8.9, 8.5}, {9.1, 2.7, 13.5, 8.5}};
};

inline OfficeMap MakeOfficeMap() {
  OfficeMap office;
  RosMap& map = office.map;
  map.resolution = 0.05;
  map.image = cv::Mat(180, 280, CV_8UC1, cv::Scalar(kOccupiedPixel));
  Paint(map, office.corridor, kFreePixel);
  for (const Rect& room : office.rooms) {
    Paint(map, room, kFreePixel);
    const double door_x = 0.5 * (room.x0 + room.x1);
    Paint(map, Rect{door_x - 0.5, 2.45, door_x + 0.5, 2.75}, kFreePixel);  // the door
  }
  return office;
}

// Distance from p to the nearest cell that is not free (its square), by brute force over the
// blocking cells next to free space (and the map border).
class BlockingCells {
 public:
  explicit BlockingCells(const RosMap& map) : resolution_(map.resolution) {
    const int rows = map.image.rows, cols = map.image.cols;
    auto free = [&](int r, int c) {
      return r >= 0 && c >= 0 && r < rows && c < cols &&
             ClassifyPixel(map.image.at<uint8_t>(r, c)) == CellState::kFree;
    };
    for (int r = -1; r <= rows; ++r) {
      for (int c = -1; c <= cols; ++c) {
        if (free(r, c)) continue;
        bool borders_free = false;
        for (int dr = -1; dr <= 1; ++dr) {
          for (int dc = -1; dc <= 1; ++dc) borders_free |= free(r + dr, c + dc);
        }
        if (borders_free) {
          centres_.push_back({(c + 0.5) * resolution_, (rows - r - 0.5) * resolution_});
        }
      }
    }
  }
  double DistanceTo(double x, double y) const {
    double best = 1e9;
    const double h = resolution_ / 2;
    for (const auto& c : centres_) {
      const double dx = std::max(std::abs(x - c[0]) - h, 0.0);
      const double dy = std::max(std::abs(y - c[1]) - h, 0.0);
      best = std::min(best, std::hypot(dx, dy));
    }
    return best;
  }

 private:
  double resolution_;
  std::vector<std::array<double, 2>> centres_;
};

}  // namespace millimap::testing_util
