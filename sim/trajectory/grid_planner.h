#pragma once
// Shortest paths over the free space of a map with clearance. The planning grid groups the
// map's cells into square blocks of about `cell_m`; a block is traversable when every point of it
// keeps `clearance_m` from all blocking cells, so every straight move between the centres of
// neighbouring traversable blocks keeps the clearance too (diagonal moves need both side blocks
// traversable: no corner cutting). Step costs are length times a penalty that grows as the
// clearance drops below `preferred_clearance_m`, which keeps routes in the middle of corridors.
// A* (Hart, Nilsson & Raphael 1968) with the octile-distance heuristic, admissible since every
// penalty is >= 1; Dijkstra for "nearest cell such that ...".

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "sim/core/field_table.h"
#include "sim/trajectory/clearance_map.h"

namespace millimap {

struct PlannerOptions {
  // Least distance from the path to any blocking cell, m: a TurtleBot 2-sized base (Kobuki,
  // 351.5 mm across: radius 0.18 m) plus 7 cm for tracking. On a 5 cm map the map's cells and
  // the planning grid cost up to 0.3 m more, so it passes every doorway of 0.80 m or wider,
  // wherever it lies on the grid (the generated buildings' doors are 0.84 m and up), and only
  // some of 0.76-0.78 m.
  double clearance_m = 0.25;
  double cell_m = 0.1;                 // planning block size, m (rounded to whole map cells)
  double preferred_clearance_m = 0.8;  // no penalty beyond this clearance, m
  double clearance_weight = 2.0;       // step cost factor at zero extra clearance: 1 + weight

  bool IsValid(std::string* error) const;
};

// Its keys (the robot: and route: maps of configs/trajectory/default.yaml), rules and comments.
const FieldTable<PlannerOptions>& PlannerFields();

class GridPlanner {
 public:
  GridPlanner(const ClearanceMap& map, const PlannerOptions& options);

  const ClearanceMap& map() const { return map_; }
  const PlannerOptions& options() const { return options_; }
  int rows() const { return rows_; }
  int cols() const { return cols_; }
  int num_cells() const { return rows_ * cols_; }
  double cell_size() const { return block_ * map_.resolution(); }

  bool Traversable(int cell) const { return cell >= 0 && cost_factor_[cell] > 0; }
  // The planning cell holding p, or -1 outside the grid.
  int CellOf(const Eigen::Vector2d& p) const;
  Eigen::Vector2d Centre(int cell) const;
  // The traversable cell nearest to p within max_m, or -1.
  int NearestTraversable(const Eigen::Vector2d& p, double max_m) const;

  // Traversable cells connected to `start` (including it), in breadth-first order.
  std::vector<int> Reachable(int start) const;
  // Cells from start to goal, both included; empty when unreachable.
  std::vector<int> AStar(int start, int goal) const;
  // Cells from start to the cheapest-to-reach cell with is_goal(cell); empty if none.
  std::vector<int> PathToNearest(int start, const std::function<bool(int)>& is_goal) const;
  // Cell path as world points.
  std::vector<Eigen::Vector2d> ToPoints(const std::vector<int>& cells) const;

 private:
  std::vector<int> Search(int start, int goal, const std::function<bool(int)>& is_goal) const;

  const ClearanceMap& map_;
  PlannerOptions options_;
  int block_ = 1;
  int rows_ = 0, cols_ = 0;
  std::vector<double> cost_factor_;  // per cell: 0 when blocked, else >= 1
  std::vector<Eigen::Vector2d> centres_;
};

}  // namespace millimap
