#pragma once
// The odometry motion model of a differential-drive robot, sampled: sample_motion_model_odometry
// (Thrun, Burgard & Fox, Probabilistic Robotics, 2005, table 5.6), in the corrected form ROS
// amcl calls "diff-corrected" (amcl_odom.cpp, ODOM_MODEL_DIFF_CORRECTED):
//   - the odometry's motion from the last update is split into a first turn delta_rot1, a
//     straight line delta_trans and a second turn delta_rot2; a move shorter than 1 cm has no
//     first turn (its direction is noise);
//   - each is perturbed by zero-mean Gaussian noise whose VARIANCE (not standard deviation, the
//     error of amcl's older "diff" model) is alpha1 rot^2 + alpha2 trans^2 for the turns and
//     alpha3 trans^2 + alpha4 (rot1^2 + rot2^2) for the line;
//   - a turn's noise uses the smaller of |rot| and |pi - rot|, so driving backwards is not
//     taken for a half turn.
// Defaults: amcl's odom_alpha1..4 = 0.2 (ROS wiki, amcl parameters).

#include <string>

#include "mapping/sensor_track.h"
#include "sim/core/random.h"

namespace millimap::mapping {

struct OdometryMotionOptions {
  double alpha1 = 0.2;  // rotation noise from rotation
  double alpha2 = 0.2;  // rotation noise from translation
  double alpha3 = 0.2;  // translation noise from translation
  double alpha4 = 0.2;  // translation noise from rotation
  bool IsValid(std::string* error) const;
};

// The odometry's motion between two of its poses, decomposed once for every particle.
struct OdometryMotion {
  double rot1 = 0, trans = 0, rot2 = 0;  // rad, m, rad
  double rot1_noise = 0, rot2_noise = 0;  // rad: the turns as their noise sees them
};

// (a - b) wrapped to (-pi, pi].
double AngleDiff(double a, double b);

OdometryMotion DecomposeOdometry(const Pose2& from, const Pose2& to);

// `pose` moved by `motion` with noise drawn from `rng`.
Pose2 SampleOdometryMotion(const Pose2& pose, const OdometryMotion& motion,
                           const OdometryMotionOptions& options, Random& rng);

}  // namespace millimap::mapping
