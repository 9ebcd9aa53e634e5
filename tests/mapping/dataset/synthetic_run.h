#pragma once
// Small Recordings for the dataset tests, written with RecordingWriter (no simulator): a box room
// (tools/fixtures/box_room.h) scanned by a planar lidar and seen by a sparse radar (every 8th lidar
// ray within 6 m) from known poses along a loop. Frames lie half-way between recorded poses, so the
// mapper has to interpolate; the sensors sit at known extrinsics, the lidar turned by 90 degrees,
// so the mapper has to apply them.

#include <Eigen/Geometry>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/recording/recording_writer.h"
#include "tools/fixtures/box_room.h"

namespace millimap::mapping::testing {

inline PoseStamped Stamped(double t, const Eigen::Isometry3d& pose, double dx = 0) {
  const Eigen::Quaterniond q(pose.linear());
  PoseStamped p;
  p.t = t;
  p.x = pose.translation().x() + dx;
  p.y = pose.translation().y();
  p.z = pose.translation().z();
  p.qx = q.x();
  p.qy = q.y();
  p.qz = q.z();
  p.qw = q.w();
  return p;
}

struct SyntheticRunOptions {
  fixtures::BoxRoom room{-4.95, -4.95, 4.95, 4.95};  // a 9.9 m square room
  int poses = 81;         // along the loop; frames at every other pose
  int rays = 720;         // lidar beams per scan
  double odom_dx = 0.5;   // m; the odometry is the truth shifted by this in x
  bool radar = true;      // write radar frames
  bool lidar = true;      // write lidar scans
  std::string scene = "box_room";
  uint64_t seed = 7;
};

inline double Yaw(const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d heading = pose.linear() * Eigen::Vector3d::UnitX();
  return std::atan2(heading.y(), heading.x());
}

// The planar pose half-way between two planar poses.
inline Eigen::Isometry3d MidPose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  const double turn = std::remainder(Yaw(b) - Yaw(a), 2 * M_PI);
  const Eigen::Vector3d mid = 0.5 * (a.translation() + b.translation());
  return PlanarPose(mid.x(), mid.y(), Yaw(a) + 0.5 * turn, mid.z());
}

// Writes the run to `dir` (replacing it).
inline void WriteSyntheticRun(const std::string& dir, const SyntheticRunOptions& o = {}) {
  std::filesystem::remove_all(dir);
  Eigen::Isometry3d lidar_extrinsic = Eigen::Isometry3d::Identity();
  lidar_extrinsic.translation() = Eigen::Vector3d(0.1, 0.0, 1.0);
  lidar_extrinsic.rotate(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  Eigen::Isometry3d radar_extrinsic = Eigen::Isometry3d::Identity();
  radar_extrinsic.translation() = Eigen::Vector3d(0.2, 0.0, 0.3);

  RecordingHeader header;
  header.scene = o.scene;
  header.seed = o.seed;
  header.smoke_extinction_per_m = 0.25;
  header.source = "dataset test";
  header.radar.present = true;
  header.radar.rate_hz = 10;
  header.radar.extrinsic = SensorExtrinsic::FromIsometry(radar_extrinsic);
  header.lidar.present = true;
  header.lidar.rate_hz = 10;
  header.lidar.extrinsic = SensorExtrinsic::FromIsometry(lidar_extrinsic);
  RecordingWriterOptions writer_options;
  writer_options.checkpoint_interval_s = 1e9;
  RecordingWriter writer(dir, header, writer_options);

  const std::vector<Eigen::Isometry3d> loop = fixtures::BoxRoomLoop(o.room, o.poses, 1.5);
  for (int i = 0; i < o.poses; ++i) {
    const double t = 0.05 * i;
    if (i % 2 == 0) {  // recorded poses: the even ones
      writer.AddTruthPose(Stamped(t, loop[i]));
      writer.AddOdomPose(Stamped(t, loop[i], o.odom_dx));
      continue;
    }
    if (i + 1 >= o.poses) break;
    const Eigen::Isometry3d body = MidPose(loop[i - 1], loop[i + 1]);
    if (o.lidar) {
      const Scan scan = fixtures::SimulateBoxRoomScan(o.room, body * lidar_extrinsic, o.rays, 40.0);
      LidarScan lidar;
      lidar.time = t;
      for (size_t k = 0; k < scan.points.size(); ++k) {
        if (!scan.max_range.empty() && scan.max_range[k]) continue;
        LidarPoint p;
        p.x = scan.points[k].x();
        p.y = scan.points[k].y();
        p.z = scan.points[k].z();
        lidar.points.push_back(p);
      }
      writer.WriteLidar(lidar);
    }
    if (o.radar) {
      const Scan scan =
          fixtures::SimulateBoxRoomScan(o.room, body * radar_extrinsic, o.rays / 8, 40.0);
      RadarFrame radar;
      radar.time = t;
      for (const Eigen::Vector3f& q : scan.points) {
        if (q.norm() > 6.0f) continue;
        RadarPoint p;
        p.x = q.x();
        p.y = q.y();
        p.z = q.z();
        p.snr_db = 20;
        radar.points.push_back(p);
      }
      writer.WriteRadar(radar);
    }
  }
  writer.Finish();
}

}  // namespace millimap::mapping::testing
