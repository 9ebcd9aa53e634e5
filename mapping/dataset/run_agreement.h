#pragma once
// Whether a run's training pair lines up: how far its odometry drifted from the true poses, and
// how well its lidar map (the pair's target) agrees with the floor's truth on the same grid.
//
// - Drift: at every odometry pose, the distance to the true position and the heading difference
//   at the same time (the truth interpolated as the mapper does, mapping/recording_mapper.h);
//   the largest and the last of each.
// - Agreement: the lidar map against the truth's visible surface (mapping/visible_truth.h: a
//   range sensor only sees the faces of walls), as mapping/metrics.h measures it: occupied IoU,
//   Chamfer distance and the cell counts.
// A run mapped with drifting odometry smears its lidar walls and shifts them off the truth's;
// the pair then teaches the network the wrong map. `dataset` reports both for every run and
// warns when the drift passes the tolerance.

#include <string>
#include <vector>

#include "mapping/metrics.h"
#include "sim/recording/recording.h"

namespace millimap::mapping {

struct OdometryDrift {
  bool measured = false;         // false: the run has no odometry (or no overlap with the truth)
  double max_position_m = 0;     // largest |odometry - truth| position, m
  double end_position_m = 0;     // at the last odometry pose, m
  double max_heading_rad = 0;    // largest |heading difference|, rad
  double end_heading_rad = 0;    // at the last odometry pose, rad
  std::string ToString() const;  // "max 0.05 m, 0.4 deg; end 0.03 m, 0.2 deg"
};

// Drift of `odom` against `truth` (both sorted by time); poses of `odom` outside the truth's
// time span are left out.
OdometryDrift MeasureOdometryDrift(const std::vector<PoseStamped>& truth,
                                   const std::vector<PoseStamped>& odom);

// How much drift a pair tolerates: the dataset's cells are 0.1 m, so 0.2 m is two cells; 2 deg
// turns a wall half a 6.4 m patch away by 0.11 m, about a cell.
struct DriftTolerance {
  double position_m = 0.2;
  double heading_deg = 2.0;
  bool IsValid(std::string* error) const;  // error names the flag
};

// True when `drift` was measured and passes either tolerance.
bool DriftExceeds(const OdometryDrift& drift, const DriftTolerance& tolerance);

// The lidar map's agreement with the truth: both map_saver pixel rasters (CV_8UC1) of one grid
// of `resolution` m cells; the truth reduced to its visible surface.
MapMetrics LidarAgreement(const cv::Mat& lidar_pixels, const cv::Mat& truth_pixels,
                          double resolution);

}  // namespace millimap::mapping
