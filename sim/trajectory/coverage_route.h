#pragma once
// Robot mode: an automatic route that covers the free floor of a RosMap.
//  1. Free space with clearance (ClearanceMap, GridPlanner): the robot keeps clearance_m.
//  2. Goals: a lattice of candidate cells every goal_spacing_m over the free space reachable
//     from the start. A candidate counts as covered once the robot has passed within
//     coverage_radius_m of it with a clear line of sight, so corridors are covered on the way
//     and every room (whose candidates no corridor pose can see) gets entered.
//  3. Greedy nearest-first order: from where the robot is, Dijkstra to the cheapest uncovered
//     candidate (a frontier of unvisited free space), repeated until all are covered.
//  4. Each leg is shortcut and rounded into lines, arcs and turns (drive_path.h), and followed
//     under the speed, acceleration and turn-rate limits (motion_profile.h).

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "sim/core/field_table.h"
#include "sim/core/ros_map.h"
#include "sim/trajectory/drive_path.h"
#include "sim/trajectory/grid_planner.h"
#include "sim/trajectory/motion_profile.h"
#include "sim/trajectory/trajectory.h"

namespace millimap {

struct CoverageOptions {
  PlannerOptions planner;          // clearance and planning grid
  SmoothingOptions smoothing;      // shortcuts and fillet arcs
  MotionLimits motion;             // speed, acceleration, turn rate
  double goal_spacing_m = 1.0;     // spacing of the candidate lattice, m
  double coverage_radius_m = 1.5;  // a candidate is covered when seen within this range, m
  double body_height_m = 0;        // z of the body frame (robot base on the floor: 0), m
  std::optional<Pose2D> start;     // start pose; default: the most open reachable cell of the
                                   // largest free region, heading +x
  // Without `start`: the traversable cell nearest this point (within kStartSnapM), heading +x;
  // for a start "in this corridor" where its exact centre may not keep the clearance.
  std::optional<Eigen::Vector2d> start_near;

  bool IsValid(std::string* error) const;
};

// The keys of a route map (robot:, handheld.route:): the planner's, smoothing's and motion
// limits' and its own; `start` ([x, y, yaw], optional) is read by the config layer.
const FieldTable<CoverageOptions>& CoverageFields();

struct CoverageRoute {
  Pose2D start;
  std::vector<Eigen::Vector2d> goals;     // candidates chosen as goals, in visiting order
  std::vector<Eigen::Vector2d> polyline;  // the shortcut route through all legs
  std::vector<DrivePrimitive> drive;      // lines, arcs and turns
  Trajectory trajectory;                  // body poses from t = 0
  size_t candidates = 0;                  // lattice candidates reachable from the start
  size_t covered = 0;                     // of which covered (all, unless the loop was cut)
  double reachable_area_m2 = 0;           // free area the robot can reach from the start, m^2
};

// The route covers every candidate reachable from the start: driven to the end, it has covered
// the whole reachable area. InputError when the map has no free space that keeps the clearance
// (no reachable room), when an explicit start does not keep it, or when the robot cannot move
// (its region is so small that the start sees all of it).
CoverageRoute PlanCoverageRoute(const RosMap& map, const CoverageOptions& options);

// The parts shared with the other modes: the start cell (explicit or automatic) and drive paths
// between two points. Both throw InputError naming `what` when there is no way.
constexpr double kStartSnapM = 1.0;  // how far start_near may lie from the chosen cell, m
int ChooseStartCell(const GridPlanner& planner, const std::optional<Pose2D>& start,
                    const std::optional<Eigen::Vector2d>& start_near = std::nullopt);
std::vector<Eigen::Vector2d> PlanLeg(const GridPlanner& planner, int from, int to,
                                     const std::string& what);

}  // namespace millimap
