#include "sim/trajectory/coverage_route.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "sim/core/error.h"
#include "sim/core/number_text.h"

namespace millimap {

const FieldTable<CoverageOptions>& CoverageFields() {
  using C = CoverageOptions;
  static const FieldTable<CoverageOptions> table = Join<C>({
      Inline("", &C::planner, PlannerFields()),
      Inline("", &C::smoothing, SmoothingFields()),
      Inline("", &C::motion, MotionLimitsFields()),
      {Field("goal_spacing_m", &C::goal_spacing_m, Above(0, "m"),
             "lattice of coverage candidates, m"),
       Field("coverage_radius_m", &C::coverage_radius_m, Above(0, "m"),
             "a candidate counts as covered when seen within this range, m"),
       Field("body_height_m", &C::body_height_m, AnyValue(),
             "z of the body frame (robot base on the floor), m")},
  });
  return table;
}

// The rules of each key are in the table; the parts check their keys against each other.
bool CoverageOptions::IsValid(std::string* error) const {
  if (!CheckFields(CoverageFields(), *this, error)) return false;
  return planner.IsValid(error) && smoothing.IsValid(error) && motion.IsValid(error);
}

int ChooseStartCell(const GridPlanner& planner, const std::optional<Pose2D>& start,
                    const std::optional<Eigen::Vector2d>& start_near) {
  const std::string clearance = FormatNumber(planner.options().clearance_m);
  if (start) {
    const int cell = planner.CellOf({start->x, start->y});
    RequireInput(planner.Traversable(cell), "start " + start->ToString(),
                 "is not in free space with " + clearance + " m clearance");
    return cell;
  }
  if (start_near) {
    const int cell = planner.NearestTraversable(*start_near, kStartSnapM);
    RequireInput(cell >= 0,
                 "start near (" + FormatNumber(start_near->x()) + ", " +
                     FormatNumber(start_near->y()) + ")",
                 "no free space within " + FormatNumber(kStartSnapM) + " m keeps " + clearance +
                     " m clearance");
    return cell;
  }
  // The largest connected free region; in it, the cell with the most clearance.
  std::vector<char> seen(planner.num_cells(), 0);
  std::vector<int> best_region;
  for (int cell = 0; cell < planner.num_cells(); ++cell) {
    if (seen[cell] || !planner.Traversable(cell)) continue;
    std::vector<int> region = planner.Reachable(cell);
    for (int c : region) seen[c] = 1;
    if (region.size() > best_region.size()) best_region = std::move(region);
  }
  RequireInput(!best_region.empty(), "map",
               "no free space keeps the robot's clearance of " + clearance +
                   " m: there is no room the robot can reach");
  int best = best_region.front();
  double best_clearance = -1;
  for (int cell : best_region) {
    const double c = planner.map().ClearanceAt(planner.Centre(cell));
    if (c > best_clearance || (c == best_clearance && cell < best)) {
      best_clearance = c;
      best = cell;
    }
  }
  return best;
}

std::vector<Eigen::Vector2d> PlanLeg(const GridPlanner& planner, int from, int to,
                                     const std::string& what) {
  const std::vector<int> cells = planner.AStar(from, to);
  RequireInput(!cells.empty(), what, "cannot be reached with the robot's clearance");
  return planner.ToPoints(cells);
}

namespace {

// `value` with `digits` decimals, for messages.
std::string Rounded(double value, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << value;
  return s.str();
}

// Marks the candidates within `radius` of p with a line of sight as covered.
size_t MarkCovered(const ClearanceMap& map, const Eigen::Vector2d& p,
                   const std::vector<Eigen::Vector2d>& candidates, double radius,
                   std::vector<char>* covered) {
  size_t marked = 0;
  for (size_t i = 0; i < candidates.size(); ++i) {
    if ((*covered)[i] || (candidates[i] - p).norm() > radius) continue;
    if (map.LineOfSight(p, candidates[i])) {
      (*covered)[i] = 1;
      ++marked;
    }
  }
  return marked;
}

}  // namespace

CoverageRoute PlanCoverageRoute(const RosMap& map, const CoverageOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) ThrowInputError("CoverageOptions", error);
  const ClearanceMap clearance(map);
  const GridPlanner planner(clearance, options.planner);
  const int start_cell = ChooseStartCell(planner, options.start, options.start_near);

  CoverageRoute route;
  route.start = options.start.value_or(Pose2D{});
  if (!options.start) {
    const Eigen::Vector2d c = planner.Centre(start_cell);
    route.start = Pose2D{c.x(), c.y(), 0};
  }
  // Candidate lattice over the reachable cells: one per goal_spacing_m block of planner cells.
  const int stride =
      std::max(1, static_cast<int>(std::lround(options.goal_spacing_m / planner.cell_size())));
  std::vector<int> reachable = planner.Reachable(start_cell);
  std::sort(reachable.begin(), reachable.end());
  std::vector<int> candidate_cells;
  std::vector<char> is_candidate(planner.num_cells(), 0);
  for (int cell : reachable) {
    const int r = cell / planner.cols(), c = cell % planner.cols();
    if (r % stride == stride / 2 && c % stride == stride / 2) {
      candidate_cells.push_back(cell);
      is_candidate[cell] = 1;
    }
  }
  std::vector<Eigen::Vector2d> candidates = planner.ToPoints(candidate_cells);
  std::vector<int> index_of(planner.num_cells(), -1);
  for (size_t i = 0; i < candidate_cells.size(); ++i) index_of[candidate_cells[i]] = int(i);
  route.candidates = candidates.size();

  std::vector<char> covered(candidates.size(), 0);
  const Eigen::Vector2d start_point(route.start.x, route.start.y);
  MarkCovered(clearance, start_point, candidates, options.coverage_radius_m, &covered);
  int current = start_cell;
  std::vector<Eigen::Vector2d> polyline{start_point};
  const double mark_step = 0.25;  // m between coverage marks along a leg
  while (true) {
    const std::vector<int> cells = planner.PathToNearest(
        current, [&](int cell) { return is_candidate[cell] && !covered[index_of[cell]]; });
    if (cells.empty()) break;  // everything reachable is covered
    std::vector<Eigen::Vector2d> leg = planner.ToPoints(cells);
    leg.front() = polyline.back();  // start exactly where the last leg ended
    double since_mark = 0;
    for (size_t i = 1; i < leg.size(); ++i) {
      since_mark += (leg[i] - leg[i - 1]).norm();
      if (since_mark >= mark_step || i + 1 == leg.size()) {
        MarkCovered(clearance, leg[i], candidates, options.coverage_radius_m, &covered);
        since_mark = 0;
      }
    }
    covered[index_of[cells.back()]] = 1;
    route.goals.push_back(leg.back());
    const std::vector<Eigen::Vector2d> shortcut = ShortcutPath(
        clearance, leg, options.planner.clearance_m, options.smoothing.shortcut_lookahead);
    polyline.insert(polyline.end(), shortcut.begin() + 1, shortcut.end());
    current = cells.back();
  }
  route.covered = static_cast<size_t>(std::count(covered.begin(), covered.end(), 1));
  route.reachable_area_m2 =
      static_cast<double>(reachable.size()) * planner.cell_size() * planner.cell_size();
  if (route.goals.empty()) {
    // Every candidate is seen from the start: there is nowhere to drive to.
    ThrowInputError("map", "the robot cannot move: the free region it fits in around (" +
                               Rounded(route.start.x, 2) + ", " + Rounded(route.start.y, 2) +
                               ") m is " + Rounded(route.reachable_area_m2, 1) +
                               " m^2 (clearance " +
                               FormatNumber(options.planner.clearance_m) +
                               " m), all of it seen from the start; a route needs room to drive");
  }
  route.polyline = polyline;
  route.drive = BuildDrivePath(clearance, polyline, route.start.yaw, options.planner.clearance_m,
                               options.smoothing);
  route.trajectory.Append(MakePose(0, route.start, options.body_height_m));
  AppendDrive(route.drive, options.motion, options.body_height_m, 0, &route.trajectory);
  return route;
}

}  // namespace millimap
