#pragma once
// A bag as the ROS importer sees it, whatever its storage: ROS 1 .bag (rosbag_storage), ROS 2
// MCAP or SQLite (our readers). Each source lists its topics and delivers the messages of the
// topics asked for, decoded into ros_messages.h structs, in the order of their record time.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sim/recording/import/ros_messages.h"

namespace millimap {

struct RosTopic {
  std::string name;      // e.g. "/ti_mmwave/radar_scan_pcl"
  std::string type;      // normalised ROS 1 style, e.g. "sensor_msgs/PointCloud2"
  uint64_t messages = 0;
  double first_time = 0, last_time = 0;  // record times of the first and last message, s
};

// How a read went: messages delivered, and messages dropped (only with salvage).
struct RosReadStats {
  uint64_t delivered = 0;
  uint64_t dropped = 0;
  std::string first_drop;  // why the first dropped message was dropped
};

class RosBagSource {
 public:
  virtual ~RosBagSource() = default;

  // The file (or bag folder) read, for messages.
  virtual const std::string& path() const = 0;
  // "ros1 bag", "ros2 mcap", "ros2 sqlite": the start of the Recording's `source`.
  virtual std::string kind() const = 0;
  virtual std::vector<RosTopic> Topics() const = 0;

  // Delivers every message on `topics` (all of readable types, see IsReadableRosType) to
  // `visit` in record-time order until `visit` returns false. A message that cannot be read (a
  // truncated or corrupt chunk, a buffer shorter than its message) is an InputError naming the
  // file, the offset and what was expected, unless `salvage`: it is then dropped and counted.
  virtual RosReadStats Read(const std::vector<std::string>& topics, bool salvage,
                            const std::function<bool(const RosBagMessage&)>& visit) = 0;
};

}  // namespace millimap
