#pragma once
// Ray traversal over a 2-D grid of unit cells: the fast voxel traversal of Amanatides & Woo,
// "A Fast Voxel Traversal Algorithm for Ray Tracing", Eurographics 1987 (the DDA OctoMap uses).
//
// Coordinates are in cell units: cell (i, j) covers [i, i+1) x [j, j+1), so a point p lies in
// cell (floor(p.x), floor(p.y)). The traversal visits the start cell, every cell whose interior
// the segment crosses, and the end cell, in order from start to end. Where the segment passes
// exactly through a cell corner it steps diagonally (it touches the two side cells only at a
// point, so they are not visited). A segment that starts on a cell boundary starts in the cell
// that contains the start point (floor), even if it then leaves that cell at once.

#include <Eigen/Core>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

namespace millimap::mapping {

struct GridCell {
  int x = 0;
  int y = 0;
  bool operator==(const GridCell& other) const { return x == other.x && y == other.y; }
  bool operator!=(const GridCell& other) const { return !(*this == other); }
  std::string ToString() const;
};

// The cell containing `point` (cell units).
inline GridCell CellOf(const Eigen::Vector2d& point) {
  return {static_cast<int>(std::floor(point.x())), static_cast<int>(std::floor(point.y()))};
}

// Calls visit(x, y) for each cell from the cell of `start` to the cell of `end` (both in cell
// units), in order, both included. A visitor that returns bool stops the walk by returning
// false (a ray cast that ends at the first solid cell). Header-only so the grid's inner loop
// inlines.
template <typename Visitor>
inline void VisitRayCells(const Eigen::Vector2d& start, const Eigen::Vector2d& end,
                          Visitor&& visit) {
  const auto keep_going = [&visit](int cx, int cy) {
    if constexpr (std::is_same_v<std::invoke_result_t<Visitor&, int, int>, bool>) {
      return visit(cx, cy);
    } else {
      visit(cx, cy);
      return true;
    }
  };
  const GridCell first = CellOf(start);
  const GridCell last = CellOf(end);
  int x = first.x;
  int y = first.y;
  if (!keep_going(x, y)) return;
  if (first == last) return;
  const double dx = end.x() - start.x();
  const double dy = end.y() - start.y();
  const int step_x = dx > 0 ? 1 : -1;
  const int step_y = dy > 0 ? 1 : -1;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // Amanatides & Woo: t_max is the ray parameter (0 at start, 1 at end) where the ray crosses
  // the next boundary on each axis; t_delta is the parameter span of one cell on that axis.
  const double t_delta_x = dx != 0 ? 1.0 / std::abs(dx) : kInf;
  const double t_delta_y = dy != 0 ? 1.0 / std::abs(dy) : kInf;
  double t_max_x = dx > 0 ? (x + 1 - start.x()) * t_delta_x
                   : dx < 0 ? (start.x() - x) * t_delta_x : kInf;
  double t_max_y = dy > 0 ? (y + 1 - start.y()) * t_delta_y
                   : dy < 0 ? (start.y() - y) * t_delta_y : kInf;
  // An axis that has reached the end cell's coordinate stops stepping (t_max = inf), and the
  // walk takes exactly |last.x - first.x| + |last.y - first.y| unit steps (a diagonal counts
  // two), whatever the rounding.
  if (x == last.x) t_max_x = kInf;
  if (y == last.y) t_max_y = kInf;
  // Crossings closer than this (in t, which runs 0 to 1) are one corner crossing, stepped
  // diagonally; it absorbs the rounding of the repeated t_delta additions.
  constexpr double kTie = 1e-9;
  int steps_left = std::abs(last.x - x) + std::abs(last.y - y);
  while (steps_left > 0) {
    if (t_max_x < t_max_y - kTie) {  // inf - kTie is inf: an exhausted axis never steps
      x += step_x;
      t_max_x = x == last.x ? kInf : t_max_x + t_delta_x;
      --steps_left;
    } else if (t_max_y < t_max_x - kTie) {
      y += step_y;
      t_max_y = y == last.y ? kInf : t_max_y + t_delta_y;
      --steps_left;
    } else {  // a corner: both crossings at once
      x += step_x;
      y += step_y;
      t_max_x = x == last.x ? kInf : t_max_x + t_delta_x;
      t_max_y = y == last.y ? kInf : t_max_y + t_delta_y;
      steps_left -= 2;
    }
    if (!keep_going(x, y)) return;
  }
}

// The cells VisitRayCells visits, as a list.
std::vector<GridCell> TraverseCells(const Eigen::Vector2d& start, const Eigen::Vector2d& end);

}  // namespace millimap::mapping
