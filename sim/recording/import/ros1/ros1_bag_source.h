#pragma once
// ROS 1 bags (format 2.0) through Debian's rosbag_storage, the reference implementation: every
// chunk compression it knows (none, bz2, lz4), the bag's index, and the generated message
// classes of sensor_msgs, nav_msgs and tf2_msgs to decode. This header is free of ROS: the ROS
// libraries are linked only into millimap_ros1_import and the programs that use it.
//
// Refused, with one line naming the file: a file that is not a bag or whose index is missing
// (a bag cut short loses its index, which sits at the end: `rosbag reindex` from python3-rosbag
// rebuilds it), an unknown chunk compression, a message whose definition (MD5) differs from the
// one this build reads. rosbag_storage does not expose file offsets, so per-message errors name
// the topic, the message's number on it and its record time.

#include <memory>
#include <string>

#include "sim/recording/import/ros_bag_source.h"

namespace millimap {

// Opens `path`; InputError naming it when rosbag_storage cannot.
std::unique_ptr<RosBagSource> OpenRos1Bag(const std::string& path);

}  // namespace millimap
