#pragma once
// A trajectory: time-stamped body poses (keyframes) with interpolation, so any sensor can
// sample it at its own rate. Positions interpolate linearly and orientations by slerp between
// the keyframes around t; the motion generators place keyframes densely enough (a few cm, a
// few degrees) that this reproduces their motion.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "sim/recording/recording.h"

namespace millimap {

// A planar pose (REP-103: yaw about z, counter-clockwise from x), m and rad.
struct Pose2D {
  double x = 0, y = 0, yaw = 0;
  std::string ToString() const;
};

// Wraps an angle to [-pi, pi].
double WrapAngle(double a);

// A PoseStamped at height `z`, rotated by `yaw` about z.
PoseStamped MakePose(double t, const Pose2D& pose, double z = 0);
// The yaw of a pose's orientation (rotation about z of its heading).
double YawOf(const PoseStamped& pose);

// Poses as rigid transforms (world_T_body), and a sensor's pose from the body's and the
// stream's extrinsic (the sensor in the body frame):
// world_T_sensor = world_T_body * body_T_sensor.
Eigen::Isometry3d ToIsometry(const PoseStamped& pose);
PoseStamped FromIsometry(double t, const Eigen::Isometry3d& transform);
PoseStamped SensorPose(const PoseStamped& body, const SensorExtrinsic& extrinsic);

class Trajectory {
 public:
  Trajectory() = default;
  // Keyframes in non-decreasing time (std::invalid_argument otherwise).
  explicit Trajectory(std::vector<PoseStamped> keyframes);

  void Append(const PoseStamped& keyframe);  // t must not be earlier than the last

  bool empty() const { return keyframes_.empty(); }
  double start_time() const;
  double end_time() const;
  double duration() const { return empty() ? 0 : end_time() - start_time(); }
  const std::vector<PoseStamped>& keyframes() const { return keyframes_; }

  // The pose at time t, clamped to the first/last keyframe outside the time span.
  PoseStamped PoseAt(double t) const;
  // Poses every 1/rate_hz seconds from start_time() to end_time().
  std::vector<PoseStamped> Sample(double rate_hz) const;
  // Total path length of the keyframes' positions, m.
  double Length() const;

 private:
  std::vector<PoseStamped> keyframes_;
};

}  // namespace millimap
