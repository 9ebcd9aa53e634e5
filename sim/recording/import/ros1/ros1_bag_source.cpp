#include "sim/recording/import/ros1/ros1_bag_source.h"

#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_msgs/TFMessage.h>

#include <filesystem>
#include <map>

#include "sim/core/error.h"
#include "sim/core/number_text.h"

namespace millimap {
namespace {

RosHeader Convert(const std_msgs::Header& h) { return {h.stamp.toSec(), h.frame_id}; }

RosTransform Convert(const geometry_msgs::Transform& t) {
  return {{t.translation.x, t.translation.y, t.translation.z},
          {t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w}};
}

RosTransform Convert(const geometry_msgs::Pose& p) {
  return {{p.position.x, p.position.y, p.position.z},
          {p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w}};
}

std::array<double, 3> Convert(const geometry_msgs::Vector3& v) { return {v.x, v.y, v.z}; }

RosMessage Convert(const sensor_msgs::PointCloud2& m) {
  RosPointCloud2 out;
  out.header = Convert(m.header);
  out.height = m.height;
  out.width = m.width;
  for (const sensor_msgs::PointField& f : m.fields) {
    out.fields.push_back({f.name, f.offset, f.datatype, f.count});
  }
  out.is_bigendian = m.is_bigendian;
  out.point_step = m.point_step;
  out.row_step = m.row_step;
  out.data.assign(m.data.begin(), m.data.end());
  return out;
}

RosMessage Convert(const sensor_msgs::LaserScan& m) {
  RosLaserScan out;
  out.header = Convert(m.header);
  out.angle_min = m.angle_min;
  out.angle_max = m.angle_max;
  out.angle_increment = m.angle_increment;
  out.time_increment = m.time_increment;
  out.scan_time = m.scan_time;
  out.range_min = m.range_min;
  out.range_max = m.range_max;
  out.ranges = m.ranges;
  out.intensities = m.intensities;
  return out;
}

RosMessage Convert(const nav_msgs::Odometry& m) {
  RosOdometry out;
  out.header = Convert(m.header);
  out.child_frame_id = m.child_frame_id;
  out.pose = Convert(m.pose.pose);
  out.linear_velocity = Convert(m.twist.twist.linear);
  out.angular_velocity = Convert(m.twist.twist.angular);
  return out;
}

RosMessage Convert(const sensor_msgs::Imu& m) {
  RosImu out;
  out.header = Convert(m.header);
  out.orientation = {m.orientation.x, m.orientation.y, m.orientation.z, m.orientation.w};
  out.angular_velocity = Convert(m.angular_velocity);
  out.linear_acceleration = Convert(m.linear_acceleration);
  return out;
}

RosMessage Convert(const tf2_msgs::TFMessage& m) {
  RosTfMessage out;
  for (const geometry_msgs::TransformStamped& t : m.transforms) {
    out.transforms.push_back({Convert(t.header), t.child_frame_id, Convert(t.transform)});
  }
  return out;
}

// Decodes one message as type T; nullopt when its definition (MD5) is not T's.
template <typename T>
std::optional<RosMessage> Decode(const rosbag::MessageInstance& m) {
  const boost::shared_ptr<T> message = m.instantiate<T>();
  if (!message) return std::nullopt;
  return Convert(*message);
}

std::optional<RosMessage> DecodeAny(const std::string& type, const rosbag::MessageInstance& m) {
  if (type == kPointCloud2Type) return Decode<sensor_msgs::PointCloud2>(m);
  if (type == kLaserScanType) return Decode<sensor_msgs::LaserScan>(m);
  if (type == kOdometryType) return Decode<nav_msgs::Odometry>(m);
  if (type == kImuType) return Decode<sensor_msgs::Imu>(m);
  if (type == kTfMessageType) return Decode<tf2_msgs::TFMessage>(m);
  return std::nullopt;
}

class Ros1BagSource : public RosBagSource {
 public:
  explicit Ros1BagSource(const std::string& path) : path_(path) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    RequireInput(!ec, path, "cannot open file (missing?)");
    try {
      bag_.open(path, rosbag::bagmode::Read);
    } catch (const rosbag::BagException& e) {
      ThrowInputError(path, "not a readable ROS 1 bag, file of " + std::to_string(size) +
                                " bytes (rosbag_storage: " + e.what() +
                                "); a bag cut short has lost its index: `rosbag reindex` "
                                "(python3-rosbag) rebuilds it");
    }
  }

  const std::string& path() const override { return path_; }
  std::string kind() const override { return "ros1 bag"; }

  std::vector<RosTopic> Topics() const override {
    rosbag::View view(bag_);
    std::map<std::string, RosTopic> topics;
    for (const rosbag::ConnectionInfo* c : view.getConnections()) {
      RosTopic& t = topics[c->topic];
      t.name = c->topic;
      t.type = NormaliseRosType(c->datatype);
    }
    for (auto& [name, topic] : topics) {
      rosbag::View one(bag_, rosbag::TopicQuery(name));
      topic.messages = one.size();
      topic.first_time = one.getBeginTime().toSec();
      topic.last_time = one.getEndTime().toSec();
    }
    std::vector<RosTopic> out;
    for (auto& [name, topic] : topics) out.push_back(topic);
    return out;
  }

  RosReadStats Read(const std::vector<std::string>& topics, bool salvage,
                    const std::function<bool(const RosBagMessage&)>& visit) override {
    RosReadStats stats;
    if (topics.empty()) return stats;
    rosbag::View view(bag_, rosbag::TopicQuery(topics));
    std::map<std::string, uint64_t> counts;
    for (const rosbag::MessageInstance& m : view) {
      const std::string type = NormaliseRosType(m.getDataType());
      const uint64_t number = counts[m.getTopic()]++;
      const std::string where = m.getTopic() + " message " + std::to_string(number) +
                                " (record time " + FormatNumber(m.getTime().toSec()) + " s)";
      std::optional<RosMessage> message;
      std::string problem;
      try {
        message = DecodeAny(type, m);
        if (!message) {
          problem = where + ": type " + m.getDataType() + " with MD5 " + m.getMD5Sum() +
                    (IsReadableRosType(type) ? " is not the definition this build reads"
                                             : " is not a type the import reads");
        }
      } catch (const std::exception& e) {  // rosbag::BagException, ros::Exception
        problem = where + ": " + e.what();
      }
      if (!problem.empty()) {
        if (!salvage) ThrowInputError(path_, problem);
        if (stats.first_drop.empty()) stats.first_drop = path_ + ": " + problem;
        ++stats.dropped;
        continue;
      }
      ++stats.delivered;
      if (!visit(RosBagMessage{m.getTopic(), m.getTime().toSec(), std::move(*message)})) break;
    }
    return stats;
  }

 private:
  std::string path_;
  mutable rosbag::Bag bag_;
};

}  // namespace

std::unique_ptr<RosBagSource> OpenRos1Bag(const std::string& path) {
  return std::make_unique<Ros1BagSource>(path);
}

}  // namespace millimap
