#pragma once
// Time along a drive path: the robot's speed is limited by max_speed, by the turn rate on arcs
// (omega = v * curvature <= max_turn_rate) and by the acceleration (v^2 grows by at most
// 2 a ds per ds: forward and backward passes, as in time-optimal path parameterisation,
// Bobrow et al. 1985, here for a point mass with a speed cap); it stops for every turn on the
// spot, which follows a trapezoidal angular-velocity profile (max_turn_rate,
// max_angular_accel). Keyframes every sample_step_m / sample_step_s.
//
// Bounds that hold exactly: speed, linear acceleration, turn rate; the angular acceleration is
// bounded on turns on the spot, but steps at the start and end of arcs (no clothoids).

#include <string>
#include <vector>

#include "sim/core/field_table.h"
#include "sim/trajectory/drive_path.h"
#include "sim/trajectory/trajectory.h"

namespace millimap {

struct MotionLimits {
  double max_speed_mps = 0.8;           // linear speed cap, m/s (a slow indoor robot; <= 1)
  double max_accel_mps2 = 0.5;          // linear acceleration and braking, m/s^2
  double max_turn_rate_rps = 0.8;       // yaw rate cap, rad/s (about 46 deg/s)
  double max_angular_accel_rps2 = 1.5;  // yaw acceleration on turns on the spot, rad/s^2
  double sample_step_m = 0.02;          // keyframe spacing along lines and arcs, m
  double sample_step_s = 0.02;          // keyframe spacing in time on turns and dwells, s

  bool IsValid(std::string* error) const;
};

// The keys of its config form (all but the sample steps), rules and comments.
const FieldTable<MotionLimits>& MotionLimitsFields();

// Appends the motion along `path` to `trajectory` (which may be empty: then it starts at
// `start_time`), with the body at height z. The robot is at rest at the start and the end.
void AppendDrive(const std::vector<DrivePrimitive>& path, const MotionLimits& limits, double z,
                 double start_time, Trajectory* trajectory);

// Appends a turn on the spot by `turn` rad from the trajectory's last pose.
void AppendTurn(double turn, const MotionLimits& limits, Trajectory* trajectory);
// Appends standing still for `duration_s`.
void AppendDwell(double duration_s, const MotionLimits& limits, Trajectory* trajectory);

}  // namespace millimap
