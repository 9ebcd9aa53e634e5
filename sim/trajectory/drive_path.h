#pragma once
// From a planned polyline to a path a differential-drive robot can follow: straight lines,
// circular arcs and turns on the spot. First the polyline is shortened by greedy shortcuts
// (skip to the furthest later vertex still reachable in a straight line with clearance), then
// each corner is rounded by a fillet arc tangent to both segments (radius up to max_radius_m,
// shrunk to fit the segments and the clearance); a corner that admits no arc of at least
// min_radius_m, or turns by more than max_fillet_turn_rad, becomes a turn on the spot.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "sim/core/field_table.h"
#include "sim/trajectory/clearance_map.h"

namespace millimap {

struct DrivePrimitive {
  enum class Kind { kLine, kArc, kTurn };
  Kind kind = Kind::kLine;
  Eigen::Vector2d start{0, 0};  // position at the start, m
  double heading = 0;           // heading at the start, rad
  double length = 0;            // kLine, kArc: path length, m
  double curvature = 0;         // kArc: signed 1/radius, 1/m (positive turns left)
  double turn = 0;              // kTurn: signed heading change, rad

  // Position and heading after `s` metres (kLine, kArc) or at the end (kTurn).
  Eigen::Vector3d At(double s) const;
  std::string ToString() const;
};

struct SmoothingOptions {
  double max_radius_m = 0.6;         // largest fillet radius, m
  double min_radius_m = 0.15;        // smaller corners turn on the spot, m
  double max_fillet_turn_rad = 2.6;  // sharper corners (about 150 deg) turn on the spot
  size_t shortcut_lookahead = 400;   // vertices tried ahead when shortcutting

  bool IsValid(std::string* error) const;
};

// The keys of its config form (all but shortcut_lookahead), rules and comments.
const FieldTable<SmoothingOptions>& SmoothingFields();

// Greedy shortcutting; every kept segment satisfies map.SegmentClear(a, b, clearance). The
// first and last points stay.
std::vector<Eigen::Vector2d> ShortcutPath(const ClearanceMap& map,
                                          const std::vector<Eigen::Vector2d>& points,
                                          double clearance, size_t lookahead);

// Lines, fillet arcs and turns along `polyline` (consecutive duplicates are dropped). The robot
// starts at polyline[0] with `start_heading` (a turn on the spot first if it differs). Arcs
// keep `clearance` on `map`.
std::vector<DrivePrimitive> BuildDrivePath(const ClearanceMap& map,
                                           const std::vector<Eigen::Vector2d>& polyline,
                                           double start_heading, double clearance,
                                           const SmoothingOptions& options);

}  // namespace millimap
