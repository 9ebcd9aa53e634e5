#include "mapping/recording_mapper.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sim/core/error.h"
#include "sim/core/progress.h"

namespace millimap::mapping {

const char* ToString(MapSensor sensor) { return sensor == MapSensor::kRadar ? "radar" : "lidar"; }
const char* ToString(PoseSource source) { return source == PoseSource::kTruth ? "truth" : "odom"; }

MapSensor ParseMapSensor(const std::string& text, const std::string& where) {
  if (text == "radar") return MapSensor::kRadar;
  if (text == "lidar") return MapSensor::kLidar;
  ThrowInputError(where, "expected radar or lidar, got '" + text + "'");
}

PoseSource ParsePoseSource(const std::string& text, const std::string& where) {
  if (text == "odom") return PoseSource::kOdometry;
  if (text == "truth") return PoseSource::kTruth;
  ThrowInputError(where, "expected odom or truth, got '" + text + "'");
}

// Learnt by `millimap radar fit-occupancy --poses truth` on the 42 randomised training runs of
// tools/train-reconstruction.sh (40 generated floors and the two real plans, the rig drawn from
// configs/randomisation/radarhd.yaml, December 2026): 36.5 % of the radar's events in the
// lidar's occupied cells were hits, and 2.35 % of those in its free ones. A hit so weighs +2.75
// in log-odds, 3.2 times OctoMap's +0.85; a pass -0.43, about OctoMap's -0.41.
OccupancyModel RadarOccupancyModel() {
  OccupancyModel model;
  model.prob_hit = 0.9397;
  model.prob_miss = 0.3939;
  return model;
}

bool RecordingMapOptions::IsValid(std::string* error) const {
  auto fail = [error](const char* what) {
    if (error != nullptr) *error = what;
    return false;
  };
  if (!(resolution > 0 && std::isfinite(resolution))) {
    return fail("resolution: expected a positive number of metres");
  }
  if (!(radar_sensing_radius > 0)) {
    return fail("radar_sensing_radius: expected a positive number of metres");
  }
  if (!(radar_z_min <= radar_z_max))
    return fail("radar_z_min: expected radar_z_min <= radar_z_max");
  if (!(lidar_z_min <= lidar_z_max))
    return fail("lidar_z_min: expected lidar_z_min <= lidar_z_max");
  if (!(lidar_max_range > 0)) return fail("lidar_max_range: expected a positive number of metres");
  if (!(pose_time_tolerance_s >= 0))
    return fail("pose_time_tolerance_s: expected 0 or more seconds");
  std::string model_error;
  if (!radar_model.IsValid(&model_error)) {
    if (error != nullptr) *error = "radar_model." + model_error;
    return false;
  }
  if (!lidar_model.IsValid(&model_error)) {
    if (error != nullptr) *error = "lidar_model." + model_error;
    return false;
  }
  return true;
}

std::string RecordingMapOptions::ToString() const {
  std::ostringstream s;
  s << "RecordingMapOptions{" << mapping::ToString(sensor) << ", poses " << mapping::ToString(poses)
    << ", " << resolution << " m/cell, radar radius " << radar_sensing_radius << " m, radar z ["
    << radar_z_min << ", " << radar_z_max << "] m, lidar z [" << lidar_z_min << ", " << lidar_z_max
    << "] m, lidar max range " << lidar_max_range << " m, radar " << radar_model.ToString()
    << ", lidar " << lidar_model.ToString() << "}";
  return s.str();
}

std::string RecordingMap::ToString() const {
  std::ostringstream s;
  s << "RecordingMap{" << frames_inserted << " frames inserted, " << frames_skipped
    << " skipped, " << grid.ToString() << "}";
  return s.str();
}

namespace {

Eigen::Isometry3d PoseOf(const PoseStamped& p) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(p.x, p.y, p.z);
  pose.linear() = Eigen::Quaterniond(p.qw, p.qx, p.qy, p.qz).normalized().toRotationMatrix();
  return pose;
}

}  // namespace

bool InterpolatePose(const std::vector<PoseStamped>& poses, double t, double tolerance,
                     Eigen::Isometry3d* pose) {
  if (poses.empty()) return false;
  if (t <= poses.front().t) {
    if (poses.front().t - t > tolerance) return false;
    *pose = PoseOf(poses.front());
    return true;
  }
  if (t >= poses.back().t) {
    if (t - poses.back().t > tolerance) return false;
    *pose = PoseOf(poses.back());
    return true;
  }
  // First pose later than t; its predecessor is at or before t.
  const auto after = std::upper_bound(poses.begin(), poses.end(), t,
                                      [](double time, const PoseStamped& p) { return time < p.t; });
  const PoseStamped& a = *(after - 1);
  const PoseStamped& b = *after;
  const double span = b.t - a.t;
  const double u = span > 0 ? (t - a.t) / span : 0.0;
  const Eigen::Quaterniond qa = Eigen::Quaterniond(a.qw, a.qx, a.qy, a.qz).normalized();
  const Eigen::Quaterniond qb = Eigen::Quaterniond(b.qw, b.qx, b.qy, b.qz).normalized();
  *pose = Eigen::Isometry3d::Identity();
  pose->translation() =
      (1 - u) * Eigen::Vector3d(a.x, a.y, a.z) + u * Eigen::Vector3d(b.x, b.y, b.z);
  pose->linear() = qa.slerp(u, qb).toRotationMatrix();
  return true;
}

RecordingMap MapRecording(const RecordingReader& reader, const RecordingMapOptions& options,
                          Progress* progress) {
  const std::string& run = reader.directory();
  std::string error;
  RequireInput(options.IsValid(&error), "recording map options", error);
  const RecordingHeader& header = reader.header();
  const bool radar = options.sensor == MapSensor::kRadar;
  const StreamInfo& stream = radar ? header.radar : header.lidar;
  const char* name = ToString(options.sensor);
  RequireInput(stream.present && stream.frames > 0, run,
               std::string("run has no ") + name + " frames");
  const std::vector<PoseStamped>& poses =
      options.poses == PoseSource::kTruth ? reader.truth_poses() : reader.odom_poses();
  RequireInput(!poses.empty(), run,
               std::string("run has no ") + (options.poses == PoseSource::kTruth
                                                 ? "ground-truth poses (poses_truth.txt)"
                                                 : "odometry poses (poses_odom.txt)"));
  const Eigen::Isometry3d extrinsic = stream.extrinsic.Isometry();

  OccupancyGridOptions grid_options;
  grid_options.resolution = options.resolution;
  grid_options.model = radar ? options.radar_model : options.lidar_model;
  if (radar) {
    grid_options.sensing_radius = options.radar_sensing_radius;
    grid_options.z_min = options.radar_z_min;
    grid_options.z_max = options.radar_z_max;
  } else {
    grid_options.z_min = options.lidar_z_min;
    grid_options.z_max = options.lidar_z_max;
    grid_options.max_range = options.lidar_max_range;
  }
  RecordingMap result;
  result.grid = OccupancyGrid(grid_options);
  std::vector<Eigen::Vector3f> points;
  for (size_t i = 0; i < stream.frames; ++i) {
    const double t = radar ? reader.radar_time(i) : reader.lidar_time(i);
    Eigen::Isometry3d body;
    if (!InterpolatePose(poses, t, options.pose_time_tolerance_s, &body)) {
      ++result.frames_skipped;
      if (progress != nullptr) progress->Advance();
      continue;
    }
    const Eigen::Isometry3d sensor = body * extrinsic;
    points.clear();
    if (radar) {
      for (const RadarPoint& p : reader.ReadRadar(i).points) points.emplace_back(p.x, p.y, p.z);
    } else {
      for (const LidarPoint& p : reader.ReadLidar(i).points) points.emplace_back(p.x, p.y, p.z);
    }
    result.grid.InsertScan(sensor, points);
    result.trajectory.push_back(sensor.translation().head<2>());
    ++result.frames_inserted;
    if (progress != nullptr) progress->Advance();
  }
  RequireInput(result.frames_inserted > 0, run,
               std::string("no ") + name + " frame lies within the time span of the " +
                   ToString(options.poses) + " poses");
  return result;
}

}  // namespace millimap::mapping
