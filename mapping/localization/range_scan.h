#pragma once
// A planar range scan, as a ROS sensor_msgs/LaserScan holds it: beams at equal angle steps in
// the sensor frame, each with a range; a beam that saw nothing holds range_max or more.

#include <string>
#include <vector>

namespace millimap::mapping {

struct RangeScan {
  double angle_min = 0;        // rad, bearing of beam 0 (about +z, 0 = the sensor's x axis)
  double angle_increment = 0;  // rad between beams
  double range_max = 0;        // m; ranges >= this are "no return"
  std::vector<double> ranges;  // m, one per beam

  double BeamAngle(size_t i) const { return angle_min + static_cast<double>(i) * angle_increment; }
  size_t Returns() const;  // beams with a range below range_max
  std::string ToString() const;
};

}  // namespace millimap::mapping
