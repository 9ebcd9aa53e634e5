#include "sim/recording/import/ros_topic_selection.h"

#include <algorithm>
#include <cctype>

#include "sim/core/error.h"

namespace millimap {
namespace {

bool NameHas(const std::string& name, const char* word) {
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return lower.find(word) != std::string::npos;
}

bool RadarNamed(const std::string& name) {
  return NameHas(name, "radar") || NameHas(name, "mmwave");
}

std::string Inline(const std::vector<RosTopic>& topics) {
  std::string out;
  for (const RosTopic& t : topics) out += (out.empty() ? "" : ", ") + t.name + " [" + t.type + "]";
  return out.empty() ? "none" : out;
}

const RosTopic* Find(const std::vector<RosTopic>& topics, const std::string& name) {
  for (const RosTopic& t : topics) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

struct Role {
  const char* name;  // "radar"
  const char* flag;  // "--radar-topic"
  std::vector<std::string> types;
};

// The requested topic, checked, or the one candidate (empty when none).
std::string Pick(const std::vector<RosTopic>& topics, const std::string& requested,
                 const Role& role, const std::vector<const RosTopic*>& candidates,
                 const std::string& file) {
  auto type_list = [&] {
    std::string out;
    for (const std::string& t : role.types) out += (out.empty() ? "" : " or ") + t;
    return out;
  };
  if (!requested.empty()) {
    const RosTopic* topic = Find(topics, requested);
    RequireInput(topic != nullptr, file,
                 std::string(role.flag) + ": no topic '" + requested + "' (topics: " +
                     Inline(topics) + ")");
    RequireInput(std::find(role.types.begin(), role.types.end(), topic->type) != role.types.end(),
                 file,
                 "topic '" + requested + "' has message type " + topic->type + "; the " +
                     role.name + " is read from " + type_list());
    return requested;
  }
  if (candidates.size() > 1) {
    std::string names;
    for (const RosTopic* t : candidates) names += (names.empty() ? "" : ", ") + t->name;
    ThrowInputError(file, std::string("several candidates for the ") + role.name + " (" + names +
                              "): choose one with " + role.flag);
  }
  return candidates.empty() ? std::string() : candidates.front()->name;
}

}  // namespace

RosTopicChoice ChooseRosTopics(const std::vector<RosTopic>& topics,
                               const RosTopicRequest& request, const std::string& file) {
  const Role radar{"radar", "--radar-topic", {kPointCloud2Type}};
  const Role lidar{"lidar", "--lidar-topic", {kPointCloud2Type, kLaserScanType}};
  const Role odom{"odometry", "--odom-topic", {kOdometryType}};
  const Role imu{"IMU", "--imu-topic", {kImuType}};
  RosTopicChoice choice;
  std::vector<const RosTopic*> radar_candidates, odom_candidates, imu_candidates;
  for (const RosTopic& t : topics) {
    if (t.type == kPointCloud2Type && RadarNamed(t.name)) radar_candidates.push_back(&t);
    if (t.type == kOdometryType && !RadarNamed(t.name)) odom_candidates.push_back(&t);
    if (t.type == kImuType) imu_candidates.push_back(&t);
    if (t.type == kTfMessageType) {
      (NameHas(t.name, "tf_static") ? choice.tf_static : choice.tf_dynamic).push_back(t.name);
    }
  }
  choice.radar = Pick(topics, request.radar, radar, radar_candidates, file);
  std::vector<const RosTopic*> lidar_candidates;
  for (const RosTopic& t : topics) {
    const bool cloud = t.type == kPointCloud2Type && !RadarNamed(t.name) && t.name != choice.radar;
    if (cloud || t.type == kLaserScanType) lidar_candidates.push_back(&t);
  }
  choice.lidar = Pick(topics, request.lidar, lidar, lidar_candidates, file);
  RequireInput(choice.lidar.empty() || choice.lidar != choice.radar, file,
               "topic '" + choice.lidar + "' cannot be both the radar and the lidar");
  if (!choice.lidar.empty()) choice.lidar_type = Find(topics, choice.lidar)->type;
  choice.odom = Pick(topics, request.odom, odom, odom_candidates, file);
  choice.imu = Pick(topics, request.imu, imu, imu_candidates, file);
  RequireInput(!choice.radar.empty() || !choice.lidar.empty(), file,
               "no radar (PointCloud2 named *radar* or *mmwave*) or lidar (LaserScan, "
               "PointCloud2) topic; name one with --radar-topic or --lidar-topic (topics: " +
                   Inline(topics) + ")");
  return choice;
}

std::string FormatTopicList(const std::vector<RosTopic>& topics) {
  std::string out;
  for (const RosTopic& t : topics) {
    out += "  " + t.name + "  " + t.type + "  (" + std::to_string(t.messages) + " messages)\n";
  }
  return out;
}

}  // namespace millimap
