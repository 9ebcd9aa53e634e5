#pragma once
// The ROS messages the bag importers read, as plain structs: the fields of the ROS 1 and ROS 2
// definitions (sensor_msgs, nav_msgs, tf2_msgs; identical in both) that the import uses. The
// ROS 1 reader fills them from Debian's generated message classes, the ROS 2 reader from CDR
// (ros2_messages.h); the conversion to a Recording (ros_recording_builder.h) sees only these.
// Times are seconds (sec + nanosec * 1e-9).

#include <array>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace millimap {

struct RosHeader {
  double stamp = 0;  // s; 0 where the driver left it unset
  std::string frame_id;
};

// sensor_msgs/PointField: `datatype` is 1 INT8, 2 UINT8, 3 INT16, 4 UINT16, 5 INT32, 6 UINT32,
// 7 FLOAT32, 8 FLOAT64.
struct RosPointField {
  std::string name;
  uint32_t offset = 0;
  uint8_t datatype = 0;
  uint32_t count = 1;
};

struct RosPointCloud2 {
  RosHeader header;
  uint32_t height = 0, width = 0;
  std::vector<RosPointField> fields;
  bool is_bigendian = false;
  uint32_t point_step = 0, row_step = 0;
  std::string data;  // height * row_step bytes
};

struct RosLaserScan {
  RosHeader header;
  float angle_min = 0, angle_max = 0, angle_increment = 0;  // rad
  float time_increment = 0, scan_time = 0;                  // s
  float range_min = 0, range_max = 0;                       // m
  std::vector<float> ranges, intensities;
};

// geometry_msgs/Transform or Pose: translation (m) and unit quaternion (x, y, z, w).
struct RosTransform {
  std::array<double, 3> translation{0, 0, 0};
  std::array<double, 4> rotation{0, 0, 0, 1};
};

struct RosOdometry {
  RosHeader header;            // frame_id: the fixed frame (odom)
  std::string child_frame_id;  // the body (base_link)
  RosTransform pose;           // child in frame_id
  std::array<double, 3> linear_velocity{0, 0, 0};   // m/s, child frame
  std::array<double, 3> angular_velocity{0, 0, 0};  // rad/s, child frame
};

struct RosImu {
  RosHeader header;
  std::array<double, 4> orientation{0, 0, 0, 1};
  std::array<double, 3> angular_velocity{0, 0, 0};     // rad/s, IMU frame
  std::array<double, 3> linear_acceleration{0, 0, 0};  // m/s^2, IMU frame
};

struct RosTransformStamped {
  RosHeader header;            // frame_id: the parent
  std::string child_frame_id;  // child
  RosTransform transform;      // child in parent
};

// tf2_msgs/TFMessage (and ROS 1's tf/tfMessage, the same layout).
struct RosTfMessage {
  std::vector<RosTransformStamped> transforms;
};

using RosMessage = std::variant<RosPointCloud2, RosLaserScan, RosOdometry, RosImu, RosTfMessage>;

// The message types read, by their ROS 1 names; ROS 2's "pkg/msg/Type" normalises to these.
constexpr const char* kPointCloud2Type = "sensor_msgs/PointCloud2";
constexpr const char* kLaserScanType = "sensor_msgs/LaserScan";
constexpr const char* kOdometryType = "nav_msgs/Odometry";
constexpr const char* kImuType = "sensor_msgs/Imu";
constexpr const char* kTfMessageType = "tf2_msgs/TFMessage";
constexpr const char* kTfMessageTypeRos1Legacy = "tf/tfMessage";

// "sensor_msgs/msg/PointCloud2" -> "sensor_msgs/PointCloud2"; "tf/tfMessage" ->
// "tf2_msgs/TFMessage"; other names unchanged.
std::string NormaliseRosType(const std::string& type);
// Whether the import reads messages of (normalised) `type`.
bool IsReadableRosType(const std::string& type);

// One message of a bag with its topic and the time the recorder received it.
struct RosBagMessage {
  std::string topic;
  double record_time = 0;  // s, the bag's receive time (ROS 1 record time, ROS 2 log time)
  RosMessage message;
};

}  // namespace millimap
