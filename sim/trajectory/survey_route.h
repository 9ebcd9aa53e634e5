#pragma once
// Survey mode, for the surface classifier: the robot visits each target surface, stops in front
// of it, sweeps its horizontal field of view, turns to the pose of maximum return and dwells
// while the radar records range profiles.
//
// The maximum return: a flat surface reflects specularly, so the monostatic echo peaks when
// the boresight is along the surface normal (the specular direction points back to the
// sensor); the sweep scans +-sweep_half_angle around it and the robot settles perpendicular,
// standoff_m away, with the jitter of a real operator or controller (distance and angle drawn
// from normals of the given standard deviations, seeded).

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/core/field_table.h"
#include "sim/core/ros_map.h"
#include "sim/core/semantic_class.h"
#include "sim/trajectory/coverage_route.h"
#include "sim/trajectory/trajectory.h"

namespace millimap {

struct SurveyTarget {
  Eigen::Vector3d point{0, 0, 0};   // a point on the surface, world frame, m
  Eigen::Vector3d normal{1, 0, 0};  // surface normal pointing into the free space the robot is in
  SemanticClass label = SemanticClass::kOther;
  std::string construction;  // of the surface (TriangleMesh::construction_names)
};

struct SurveyOptions {
  CoverageOptions route;                   // planner, smoothing and motion limits
  double standoff_m = 0.5;                 // distance from the surface at the stop, m
  double standoff_jitter_m = 0.03;         // std of that distance, m
  double angle_jitter_rad = 0.05;          // std of the settled heading from the normal, rad
  double sweep_half_angle_rad = M_PI / 3;  // sweep +-60 deg (the AWR1443 azimuth field of view)
  double sweep_rate_rps = 0.4;             // turn rate while sweeping, rad/s
  double dwell_s = 3.0;                    // time perpendicular at each stop, s
  double snap_radius_m = 0.3;              // stop may move this far to reach free space, m

  bool IsValid(std::string* error) const;
};

// Its keys but route (the config's survey: map takes the robot's), rules and comments.
const FieldTable<SurveyOptions>& SurveyFields();

struct SurveyStop {
  size_t target = 0;  // index into the targets
  SemanticClass label = SemanticClass::kOther;
  Pose2D pose;                            // where the robot dwells
  double distance_m = 0;                  // from the body origin to the surface, along the normal
  double incidence_rad = 0;               // boresight angle from the inward normal
  double sweep_start = 0, sweep_end = 0;  // s
  double dwell_start = 0, dwell_end = 0;  // s: record the labelled profiles in here

  std::string ToString() const;
};

struct SurveyRun {
  Trajectory trajectory;
  std::vector<SurveyStop> stops;
};

// Visits the targets in order from `start`. InputError naming the target when its stop is not
// reachable with the clearance (or the start is not free).
SurveyRun PlanSurvey(const RosMap& map, const Pose2D& start,
                     const std::vector<SurveyTarget>& targets, const SurveyOptions& options,
                     uint64_t seed);

// The label of the stop whose dwell contains time t, or nothing between dwells.
const SurveyStop* StopAt(const SurveyRun& run, double t);

}  // namespace millimap
