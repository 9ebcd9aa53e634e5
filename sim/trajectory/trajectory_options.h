#pragma once
// Which motion mode a run uses and the options of each mode (configs/trajectory/*.yaml, parsed
// by tools/config/trajectory_config.h).

#include <string>

#include "sim/core/field_table.h"
#include "sim/trajectory/coverage_route.h"
#include "sim/trajectory/pedestrian_dead_reckoning.h"
#include "sim/trajectory/survey_route.h"
#include "sim/trajectory/survey_targets.h"
#include "sim/trajectory/wheel_odometry.h"

namespace millimap {

struct TrajectoryConfig {
  std::string mode = "robot";     // robot, handheld or survey
  double pose_rate_hz = 50;       // rate of poses_truth.txt / poses_odom.txt, Hz
  CoverageOptions robot;          // robot mode route
  WheelOdometryOptions odometry;  // robot and survey modes
  HandheldOptions handheld;       // hand-held mode (route + PDR)
  SurveyOptions survey;           // survey mode (its route options are robot's)
  SurveyTargetOptions survey_targets;  // survey mode: which surfaces it stops at
  double survey_profile_rate_hz = 10;  // survey mode: range profiles per s in a dwell (milliMap)

  // Errors name the key from the document's root ("handheld.route.max_speed_mps: ...").
  bool IsValid(std::string* error) const;
};

// The keys of the config's top level but the mode maps (robot:, odometry:, handheld:, survey:,
// each read through its struct's table), and those of survey: but its targets: map
// (SurveyFields() and profile_rate_hz).
const FieldTable<TrajectoryConfig>& TrajectoryConfigFields();
const FieldTable<TrajectoryConfig>& TrajectorySurveyFields();

}  // namespace millimap
