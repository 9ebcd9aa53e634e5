#pragma once
// Which topics of a bag become which part of the Recording. A topic the user names must exist
// and have a type its role reads; otherwise the one candidate of each role is taken:
//   radar  sensor_msgs/PointCloud2 whose name has "radar" or "mmwave" in it;
//   lidar  sensor_msgs/LaserScan, or a PointCloud2 without "radar" / "mmwave" in its name;
//   odom   nav_msgs/Odometry, except ones named like the radar's (ti_mmwave_rospkg's
//          radar_odom carries a twist estimate and no pose);
//   imu    sensor_msgs/Imu;
//   tf     every tf2_msgs/TFMessage topic ("tf_static" in the name: static transforms).
// Several candidates for a role are an InputError that lists them and names the flag to choose;
// none leaves the role out. A bag that yields neither radar nor lidar is an InputError listing
// its topics.

#include <string>
#include <vector>

#include "sim/recording/import/ros_bag_source.h"

namespace millimap {

struct RosTopicRequest {
  std::string radar, lidar, odom, imu;  // empty: choose
};

struct RosTopicChoice {
  std::string radar, lidar, odom, imu;  // empty: not imported
  std::string lidar_type;               // kPointCloud2Type or kLaserScanType
  std::vector<std::string> tf_dynamic, tf_static;
};

// `file` names the bag in errors.
RosTopicChoice ChooseRosTopics(const std::vector<RosTopic>& topics,
                               const RosTopicRequest& request, const std::string& file);

// One line per topic: "  NAME  TYPE  (N messages)".
std::string FormatTopicList(const std::vector<RosTopic>& topics);

}  // namespace millimap
