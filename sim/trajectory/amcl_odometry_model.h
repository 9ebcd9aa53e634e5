#pragma once
// The odometry motion model of Thrun, Burgard & Fox, Probabilistic Robotics, table 5.6
// (sample_motion_model_odometry) as ROS AMCL implements it (amcl_odom.cpp, ODOM_MODEL_DIFF).
// The ground-truth motion is cut into increments whenever the robot has moved update_min_d or
// turned update_min_a since the last one (AMCL's update thresholds), and each increment is
// perturbed:
//   rot1  = atan2(dy, dx) - theta   (0 when trans < 1 cm),  trans = |(dx, dy)|,
//   rot2  = dtheta - rot1;
//   rot1^ = rot1  - N(0, alpha1 r1^2 + alpha2 trans^2),
//   trans^ = trans - N(0, alpha3 trans^2 + alpha4 r1^2 + alpha4 r2^2),
//   rot2^ = rot2  - N(0, alpha1 r2^2 + alpha2 trans^2),
// with N(0, var) a normal draw of that variance and r1, r2 the rotations folded to the smaller
// of |rot| and |pi - rot| (so driving backwards is not a half-turn).
//
// AMCL's alphas describe what a particle filter should assume (deliberately pessimistic), not
// what a robot's wheels measure: the `amcl` odometry profile (wheel_odometry.h) keeps them for
// stress tests.

#include <cmath>
#include <string>

#include "sim/core/field_table.h"
#include "sim/core/random.h"
#include "sim/trajectory/trajectory.h"

namespace millimap {

struct AmclOdometryNoise {
  // ROS amcl defaults (wiki.ros.org/amcl): odom_alpha1..4 = 0.2.
  double alpha1 = 0.2;             // rotation noise from rotation, rad^2/rad^2
  double alpha2 = 0.2;             // rotation noise from translation, rad^2/m^2
  double alpha3 = 0.2;             // translation noise from translation, m^2/m^2
  double alpha4 = 0.2;             // translation noise from rotation, m^2/rad^2
  double update_min_d = 0.2;       // m moved between increments (AMCL update_min_d)
  double update_min_a = M_PI / 6;  // rad turned between increments (AMCL update_min_a)

  bool IsValid(std::string* error) const;
};

// Its keys (the odometry: map of profile amcl), rules and comments.
const FieldTable<AmclOdometryNoise>& AmclOdometryFields();

// The increment of the odometry model between two planar poses.
struct OdometryIncrement {
  double rot1 = 0, trans = 0, rot2 = 0;
};
OdometryIncrement IncrementBetween(const Pose2D& from, const Pose2D& to);
// `pose` moved by `increment`.
Pose2D ApplyIncrement(const Pose2D& pose, const OdometryIncrement& increment);

// Odometry keyframes at the start and at every increment (same times as the truth there; z
// follows the truth), the noise drawn from `random`. `noise` must be valid.
Trajectory SimulateAmclOdometry(const Trajectory& truth, const AmclOdometryNoise& noise,
                                Random& random);

}  // namespace millimap
