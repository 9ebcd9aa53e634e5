#include "sim/trajectory/grid_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>

#include "sim/core/error.h"

namespace millimap {

const FieldTable<PlannerOptions>& PlannerFields() {
  using P = PlannerOptions;
  static const FieldTable<PlannerOptions> table = {
      Field("clearance_m", &P::clearance_m, AtLeast(0, "m"),
            "least distance from the body centre to any non-free cell, m"),
      Field("cell_m", &P::cell_m, Above(0, "m"), "planning grid block, m"),
      Field("preferred_clearance_m", &P::preferred_clearance_m, Above(0, "m"),
            "no cost penalty beyond this clearance, m"),
      Field("clearance_weight", &P::clearance_weight, AtLeast(0),
            "step cost factor 1 + weight * (1 - clearance / preferred)"),
  };
  return table;
}

bool PlannerOptions::IsValid(std::string* error) const {
  return CheckFields(PlannerFields(), *this, error);
}

GridPlanner::GridPlanner(const ClearanceMap& map, const PlannerOptions& options)
    : map_(map), options_(options) {
  std::string error;
  if (!options.IsValid(&error)) ThrowInputError("PlannerOptions", error);
  block_ = std::max(1, static_cast<int>(std::lround(options.cell_m / map.resolution())));
  rows_ = map.rows() / block_;
  cols_ = map.cols() / block_;
  cost_factor_.assign(static_cast<size_t>(rows_) * cols_, 0.0);
  centres_.resize(cost_factor_.size());
  // Any point of a block is within half a map-cell diagonal of one of its map cells' centres.
  const double point_margin = std::sqrt(0.5) * map.resolution();
  for (int r = 0; r < rows_; ++r) {
    for (int c = 0; c < cols_; ++c) {
      const int cell = r * cols_ + c;
      double least = std::numeric_limits<double>::infinity();
      for (int i = 0; i < block_; ++i) {
        for (int j = 0; j < block_; ++j) {
          least = std::min(least, map.CellClearance(r * block_ + i, c * block_ + j));
        }
      }
      const Eigen::Vector2d a = map.CellCentre(r * block_, c * block_);
      const Eigen::Vector2d b = map.CellCentre(r * block_ + block_ - 1, c * block_ + block_ - 1);
      centres_[cell] = 0.5 * (a + b);
      const double clearance = least - point_margin;
      if (least > 0 && clearance >= options.clearance_m) {
        const double shortfall = std::max(0.0, 1.0 - clearance / options.preferred_clearance_m);
        cost_factor_[cell] = 1.0 + options.clearance_weight * shortfall;
      }
    }
  }
}

int GridPlanner::CellOf(const Eigen::Vector2d& p) const {
  int r = 0, c = 0;
  if (!map_.CellOf(p, &r, &c)) return -1;
  r /= block_;
  c /= block_;
  if (r >= rows_ || c >= cols_) return -1;
  return r * cols_ + c;
}

Eigen::Vector2d GridPlanner::Centre(int cell) const { return centres_.at(cell); }

int GridPlanner::NearestTraversable(const Eigen::Vector2d& p, double max_m) const {
  int best = -1;
  double best_d = max_m;
  for (int cell = 0; cell < num_cells(); ++cell) {
    if (!Traversable(cell)) continue;
    const double d = (centres_[cell] - p).norm();
    if (d <= best_d) {
      if (d < best_d || best < 0) best = cell;
      best_d = d;
    }
  }
  return best;
}

std::vector<int> GridPlanner::Reachable(int start) const {
  std::vector<int> order;
  if (!Traversable(start)) return order;
  std::vector<char> seen(cost_factor_.size(), 0);
  seen[start] = 1;
  order.push_back(start);
  for (size_t head = 0; head < order.size(); ++head) {
    const int r = order[head] / cols_, c = order[head] % cols_;
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        const int nr = r + dr, nc = c + dc;
        if ((dr == 0 && dc == 0) || nr < 0 || nc < 0 || nr >= rows_ || nc >= cols_) continue;
        const int n = nr * cols_ + nc;
        if (seen[n] || !Traversable(n)) continue;
        if (dr != 0 && dc != 0 && (!Traversable(r * cols_ + nc) || !Traversable(nr * cols_ + c))) {
          continue;
        }
        seen[n] = 1;
        order.push_back(n);
      }
    }
  }
  return order;
}

std::vector<int> GridPlanner::AStar(int start, int goal) const {
  if (!Traversable(goal)) return {};
  return Search(start, goal, nullptr);
}

std::vector<int> GridPlanner::PathToNearest(int start,
                                            const std::function<bool(int)>& is_goal) const {
  return Search(start, -1, is_goal);
}

std::vector<int> GridPlanner::Search(int start, int goal,
                                     const std::function<bool(int)>& is_goal) const {
  if (!Traversable(start)) return {};
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> cost(cost_factor_.size(), inf);
  std::vector<int> parent(cost_factor_.size(), -1);
  const int gr = goal >= 0 ? goal / cols_ : 0, gc = goal >= 0 ? goal % cols_ : 0;
  auto heuristic = [&](int cell) {
    if (goal < 0) return 0.0;  // Dijkstra
    const double dr = std::abs(cell / cols_ - gr), dc = std::abs(cell % cols_ - gc);
    return (std::max(dr, dc) + (std::sqrt(2.0) - 1) * std::min(dr, dc)) * cell_size();
  };
  using Entry = std::pair<double, int>;  // (f, cell); ties broken by cell index: deterministic
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  cost[start] = 0;
  open.push({heuristic(start), start});
  int found = -1;
  while (!open.empty()) {
    const auto [f, cell] = open.top();
    open.pop();
    if (f > cost[cell] + heuristic(cell) + 1e-12) continue;  // stale entry
    if (cell == goal || (is_goal && is_goal(cell))) {
      found = cell;
      break;
    }
    const int r = cell / cols_, c = cell % cols_;
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        const int nr = r + dr, nc = c + dc;
        if ((dr == 0 && dc == 0) || nr < 0 || nc < 0 || nr >= rows_ || nc >= cols_) continue;
        const int n = nr * cols_ + nc;
        if (!Traversable(n)) continue;
        const bool diagonal = dr != 0 && dc != 0;
        if (diagonal && (!Traversable(r * cols_ + nc) || !Traversable(nr * cols_ + c))) continue;
        const double step = (diagonal ? std::sqrt(2.0) : 1.0) * cell_size() * 0.5 *
                            (cost_factor_[cell] + cost_factor_[n]);
        if (cost[cell] + step < cost[n]) {
          cost[n] = cost[cell] + step;
          parent[n] = cell;
          open.push({cost[n] + heuristic(n), n});
        }
      }
    }
  }
  std::vector<int> path;
  for (int cell = found; cell >= 0; cell = parent[cell]) path.push_back(cell);
  std::reverse(path.begin(), path.end());
  return path;
}

std::vector<Eigen::Vector2d> GridPlanner::ToPoints(const std::vector<int>& cells) const {
  std::vector<Eigen::Vector2d> points;
  for (int cell : cells) points.push_back(Centre(cell));
  return points;
}

}  // namespace millimap
