#pragma once
// SensorExtrinsic: a sensor's rigid mount, the sensor's pose in the body frame (body_T_sensor:
// it maps points from the sensor frame to the body frame; REP-103 axes x forward, y left, z up,
// metres). A Recording's stream header writes it as the 7 numbers
//   extrinsic: [x, y, z, qx, qy, qz, qw]
// (a Hamilton unit quaternion in x y z w order, as in the TUM pose files and ROS
// geometry_msgs/Pose). Every extrinsic of the project is one of these: a value built from the
// numbers is checked once, there, and consumers take its Isometry().

#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace millimap {

class SensorExtrinsic {
 public:
  // How far a quaternion's norm may be from 1: the pose files' tolerance (pose_file.h), so
  // numbers rounded to a few decimals by hand still read.
  static constexpr double kUnitTolerance = 1e-3;

  // The identity: the sensor sits at the body's origin, axes aligned.
  SensorExtrinsic() = default;

  // From x y z qx qy qz qw. InputError "<where>: ..." unless there are 7 finite numbers whose
  // quaternion is a unit one (within kUnitTolerance); `where` names their source, e.g.
  // "run/recording.yaml:20: key 'streams.radar.extrinsic'". The numbers are kept as given, so
  // Numbers() gives them back bit-exactly.
  static SensorExtrinsic FromNumbers(const std::vector<double>& numbers, const std::string& where);

  // From a rigid transform body_T_sensor; its rotation becomes a unit quaternion.
  static SensorExtrinsic FromIsometry(const Eigen::Isometry3d& body_T_sensor);

  const Eigen::Vector3d& translation() const { return translation_; }  // m, in the body frame
  const Eigen::Quaterniond& rotation() const { return rotation_; }     // as given
  // x y z qx qy qz qw, for recording.yaml.
  std::vector<double> Numbers() const;
  // body_T_sensor, its rotation from the normalised quaternion.
  Eigen::Isometry3d Isometry() const;

  bool operator==(const SensorExtrinsic& o) const;
  bool operator!=(const SensorExtrinsic& o) const { return !(*this == o); }

 private:
  SensorExtrinsic(const Eigen::Vector3d& translation, const Eigen::Quaterniond& rotation)
      : translation_(translation), rotation_(rotation) {}

  Eigen::Vector3d translation_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation_ = Eigen::Quaterniond::Identity();
};

}  // namespace millimap
