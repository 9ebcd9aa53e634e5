#pragma once
// A radar frame's points as a planar range scan for the likelihood field, the way ROS's
// pointcloud_to_laserscan turns a cloud into a LaserScan: each point (x, y in the sensor
// frame; its height ignored, a single-chip radar's elevation being coarse) falls into the beam
// of its bearing, and a beam keeps the nearest of its points; a beam with none holds range_max
// ("no return"). The beams span the radar's field of view; by default there are as many as
// amcl weighs (laser_max_beams), so every occupied beam counts.

#include <Eigen/Core>

#include <string>
#include <vector>

#include "mapping/localization/range_scan.h"
#include "mapping/visible_truth.h"

namespace millimap::mapping {

struct RadarScanOptions {
  double half_fov_rad = kRadarHalfFovRad;  // beams cover [-half_fov, +half_fov]
  int beams = 30;                          // amcl's laser_max_beams
  double range_min = 0.1;                  // m; nearer points are dropped (the sensor itself)
  double range_max = 6.0;                  // m; milliMap drops radar points beyond 6 m

  bool IsValid(std::string* error) const;  // error names the field
};

// Points in the sensor frame (m). Beam i is centred at -half_fov + (i + 0.5) * 2 half_fov / beams.
RangeScan RadarPointsToScan(const std::vector<Eigen::Vector2d>& points,
                            const RadarScanOptions& options);

}  // namespace millimap::mapping
