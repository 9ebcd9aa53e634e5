#pragma once
// A test-only occupancy grid of an axis-aligned floor plan (everything the generator makes is
// axis-aligned), for reachability checks: walls, closed panels and objects are occupied, doors
// and lift doors (open or closed) are passable. Cells are occupied when any part of an element
// touches them, so thin glass handrails still block.


#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "sim/scene/floor_plan.h"
#include "sim/scene/floor_plan_io.h"
#include "sim/scene/generator/floor_layout.h"

namespace millimap::testing {

class PlanGrid {
 public:
  static constexpr double kResolution = 0.05;  // m per cell

  explicit PlanGrid(const FloorPlan& plan, const CmRect& interior) {
    x0_ = Metres(interior.x0) - 1.0;
    y0_ = Metres(interior.y0) - 1.0;
    cells_ = cv::Mat::zeros(Index(Metres(interior.y1) + 1.0 - y0_),
                            Index(Metres(interior.x1) + 1.0 - x0_), CV_8UC1);
    for (const Wall& wall : plan.walls) {
      const int n = NumSegments(wall);
      for (int s = 0; s < n; ++s) {
        const Eigen::Vector2d a = wall.polyline[s], b = wall.polyline[(s + 1) % wall.polyline.size()];
        const double h = wall.thickness / 2;
        Fill(std::min(a.x(), b.x()) - h, std::min(a.y(), b.y()) - h, std::max(a.x(), b.x()) + h,
             std::max(a.y(), b.y()) + h, 1);
      }
    }
    for (const Opening& o : plan.openings) {
      if (o.kind != OpeningKind::kDoor && o.kind != OpeningKind::kLift && !o.open) continue;
      const Wall* wall = nullptr;
      for (const Wall& w : plan.walls) wall = w.id == o.wall ? &w : wall;
      const OpeningSpan span = LocateOpening(*wall, o);
      const Eigen::Vector2d a = wall->polyline[span.segment];
      const Eigen::Vector2d b = wall->polyline[(span.segment + 1) % wall->polyline.size()];
      const Eigen::Vector2d dir = (b - a).normalized();
      const Eigen::Vector2d p = a + dir * span.start, q = a + dir * span.end;
      const double h = wall->thickness / 2;
      // Cells whose centres lie in the hole along the wall, through the wall's whole thickness.
      const bool along_x = std::abs(dir.x()) > 0.5;
      if (along_x) {
        Clear(std::min(p.x(), q.x()), a.y() - h - kResolution, std::max(p.x(), q.x()), a.y() + h + kResolution);
      } else {
        Clear(a.x() - h - kResolution, std::min(p.y(), q.y()), a.x() + h + kResolution, std::max(p.y(), q.y()));
      }
    }
    for (const FloorObject& object : plan.objects) {
      double lx = 1e9, ly = 1e9, hx = -1e9, hy = -1e9;
      for (const Eigen::Vector2d& v : object.footprint) {
        lx = std::min(lx, v.x()), ly = std::min(ly, v.y()), hx = std::max(hx, v.x()), hy = std::max(hy, v.y());
      }
      Fill(lx, ly, hx, hy, 1);
    }
  }

  int Index(double metres) const { return static_cast<int>(std::floor(metres / kResolution)); }
  int Col(double x) const { return Index(x - x0_); }
  int Row(double y) const { return Index(y - y0_); }
  bool Occupied(int row, int col) const { return cells_.at<uint8_t>(row, col) != 0; }
  const cv::Mat& cells() const { return cells_; }

  // Free cells 4-connected to the cell at (x, y) get 2.
  void FloodFrom(double x, double y) {
    cv::Mat mask = cv::Mat::zeros(cells_.rows + 2, cells_.cols + 2, CV_8UC1);
    cv::floodFill(cells_, mask, cv::Point(Col(x), Row(y)), cv::Scalar(2), nullptr, cv::Scalar(0),
                  cv::Scalar(0), 4 | cv::FLOODFILL_FIXED_RANGE);
  }
  bool Reached(int row, int col) const { return cells_.at<uint8_t>(row, col) == 2; }

  // Free cells inside the rectangle (inset by `inset` m) that the flood did not reach.
  int UnreachedFreeCells(const CmRect& r, double inset) const {
    int count = 0;
    for (int row = Row(Metres(r.y0) + inset); row <= Row(Metres(r.y1) - inset); ++row) {
      for (int col = Col(Metres(r.x0) + inset); col <= Col(Metres(r.x1) - inset); ++col) {
        count += cells_.at<uint8_t>(row, col) == 0 ? 1 : 0;
      }
    }
    return count;
  }

 private:
  void Fill(double lx, double ly, double hx, double hy, uint8_t value) {
    for (int r = std::max(Row(ly), 0); r <= std::min(Row(hy), cells_.rows - 1); ++r) {
      for (int c = std::max(Col(lx), 0); c <= std::min(Col(hx), cells_.cols - 1); ++c) {
        cells_.at<uint8_t>(r, c) = value;
      }
    }
  }
  // Along the wall: cells whose centres are in the hole; across: every touched cell.
  void Clear(double lx, double ly, double hx, double hy) {
    const bool wide = hx - lx > hy - ly;
    const int c0 = wide ? static_cast<int>(std::ceil((lx - x0_) / kResolution - 0.5)) : Col(lx);
    const int c1 = wide ? static_cast<int>(std::floor((hx - x0_) / kResolution - 0.5)) : Col(hx);
    const int r0 = wide ? Row(ly) : static_cast<int>(std::ceil((ly - y0_) / kResolution - 0.5));
    const int r1 = wide ? Row(hy) : static_cast<int>(std::floor((hy - y0_) / kResolution - 0.5));
    for (int r = std::max(r0, 0); r <= std::min(r1, cells_.rows - 1); ++r) {
      for (int c = std::max(c0, 0); c <= std::min(c1, cells_.cols - 1); ++c) cells_.at<uint8_t>(r, c) = 0;
    }
  }

  double x0_ = 0, y0_ = 0;  // m, the lower-left corner of cell (0, 0)
  cv::Mat cells_;           // row = y, 0 free, 1 occupied, 2 reached
};

}  // namespace millimap::testing
