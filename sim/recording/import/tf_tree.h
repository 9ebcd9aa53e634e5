#pragma once
// The transforms of a bag's /tf and /tf_static topics as a tree of frames (each frame has one
// parent, as in tf2), queried for the transform between two frames at a time: the sensors'
// extrinsics (body <- sensor) and, where a bag has no odometry topic, the body's poses
// (odom <- body). Dynamic edges are interpolated between their samples (position linearly,
// orientation by slerp) and held at their first / last sample outside them; static edges hold
// one transform for all time.

#include <Eigen/Geometry>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sim/recording/import/ros_messages.h"

namespace millimap {

// A geometry_msgs Transform as an isometry (the quaternion normalised; zero: identity).
Eigen::Isometry3d ToIsometry(const RosTransform& transform);

class TfTree {
 public:
  // Adds one transform (parent = header.frame_id) at `time` s. A frame given a second parent
  // keeps its first (tf2 would flip between them; a bag that does this is inconsistent).
  void Add(const RosTransformStamped& transform, bool is_static, double time);

  bool HasFrame(const std::string& frame) const;
  std::vector<std::string> Frames() const;  // sorted

  // The transform taking coordinates in `source` to `target` at `time`; nullopt when the two
  // frames are not connected. Leading '/' in names is ignored (ROS 1 tf_prefix style).
  std::optional<Eigen::Isometry3d> Lookup(const std::string& target, const std::string& source,
                                          double time) const;
  // The sample times of the dynamic edges between `target` and `source`, sorted and unique;
  // empty when the path is static or missing.
  std::vector<double> DynamicTimes(const std::string& target, const std::string& source) const;

 private:
  struct Sample {
    double time;
    Eigen::Isometry3d parent_from_child;
  };
  struct Edge {
    std::string parent;
    bool is_static = false;
    std::vector<Sample> samples;  // sorted by time
  };
  // Frames from `frame` up to its root, `frame` first.
  std::vector<std::string> PathToRoot(const std::string& frame) const;
  Eigen::Isometry3d EdgeAt(const Edge& edge, double time) const;
  // The frames below the common ancestor on each side; false when not connected.
  bool SplitPath(const std::string& target, const std::string& source,
                 std::vector<std::string>* up_from_source,
                 std::vector<std::string>* up_from_target) const;

  std::map<std::string, Edge> edges_;  // by child frame
};

// "/base_link" -> "base_link".
std::string StripFrameSlash(const std::string& frame);

}  // namespace millimap
