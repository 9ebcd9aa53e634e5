#include "mapping/sensor_track.h"

#include <cmath>

#include "sim/core/error.h"

namespace millimap::mapping {

double PlanarYaw(const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d forward = pose.linear().col(0);
  return std::atan2(forward.y(), forward.x());
}

void RequireSensorAndPoses(const RecordingReader& run, MapSensor sensor, PoseSource poses) {
  const std::string where = run.directory() + "/" + kRecordingHeaderFile;
  const RecordingHeader& header = run.header();
  const StreamInfo& stream = sensor == MapSensor::kRadar ? header.radar : header.lidar;
  RequireInput(stream.present && stream.frames > 0, where,
               std::string("the run has no ") + ToString(sensor) + " frames (streams." +
                   ToString(sensor) + "); record it or choose the other sensor");
  const bool truth = poses == PoseSource::kTruth;
  const size_t count = truth ? run.truth_poses().size() : run.odom_poses().size();
  RequireInput(count > 0, where,
               std::string("the run has no ") + (truth ? "ground-truth poses (poses_truth.txt)"
                                                       : "odometry poses (poses_odom.txt)"));
}

std::vector<SensorTrackEntry> SensorTrack(const RecordingReader& run, MapSensor sensor,
                                          PoseSource poses, double tolerance_s) {
  RequireSensorAndPoses(run, sensor, poses);
  const bool radar = sensor == MapSensor::kRadar;
  const StreamInfo& stream = radar ? run.header().radar : run.header().lidar;
  const std::string where = run.directory() + "/" + kRecordingHeaderFile;
  const Eigen::Isometry3d extrinsic = stream.extrinsic.Isometry();
  const std::vector<PoseStamped>& stamped =
      poses == PoseSource::kTruth ? run.truth_poses() : run.odom_poses();
  std::vector<SensorTrackEntry> track;
  track.reserve(stream.frames);
  for (size_t i = 0; i < stream.frames; ++i) {
    const double t = radar ? run.radar_time(i) : run.lidar_time(i);
    Eigen::Isometry3d body;
    if (!InterpolatePose(stamped, t, tolerance_s, &body)) continue;
    const Eigen::Isometry3d at = body * extrinsic;
    track.push_back({i, t, {at.translation().x(), at.translation().y(), PlanarYaw(at)}});
  }
  RequireInput(!track.empty(), where,
               std::string("no ") + ToString(sensor) + " frame lies within the time span of the " +
                   ToString(poses) + " poses");
  return track;
}

std::vector<Pose2> PosesOf(const std::vector<SensorTrackEntry>& track) {
  std::vector<Pose2> poses;
  poses.reserve(track.size());
  for (const SensorTrackEntry& e : track) poses.push_back(e.pose);
  return poses;
}

}  // namespace millimap::mapping
