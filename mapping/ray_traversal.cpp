#include "mapping/ray_traversal.h"

#include <sstream>

namespace millimap::mapping {

std::string GridCell::ToString() const {
  std::ostringstream s;
  s << "(" << x << ", " << y << ")";
  return s.str();
}

std::vector<GridCell> TraverseCells(const Eigen::Vector2d& start, const Eigen::Vector2d& end) {
  std::vector<GridCell> cells;
  VisitRayCells(start, end, [&cells](int x, int y) { cells.push_back({x, y}); });
  return cells;
}

}  // namespace millimap::mapping
