#pragma once
// Statistics of the radar stream of a Recording (`millimap radar stats`): points per frame,
// ghost fractions (all frames, and frames taken at corridor corners), and how much sparser the
// radar is than the lidar. Imported real data has no ghost labels (no is_ghost field): its
// ghost figures are NaN (null in JSON), not 0.
//
// Corner frames. A frame is taken at a corner when, on the scene's ground-truth raster (free /
// occupied / unknown cells), the free space around the radar's position reaches at least
// `corner_long_m` in two perpendicular directions and at most `corner_short_m` in at least one
// of the other two, for one of two sets of four directions 90 degrees apart (along the map axes,
// and rotated by 45 degrees). A straight corridor (long only in two opposite directions) and an
// open room (long in all four) are not corners; an L-bend, a T-junction or a room's corner are.
// Free space is walked from the position in steps of half a cell and ends at the first cell that
// is not free (occupied, unknown or off the map).

#include <Eigen/Core>

#include <limits>
#include <string>
#include <vector>

#include "sim/core/ros_map.h"
#include "sim/recording/recording_reader.h"

namespace millimap {

struct RadarRunStatsOptions {
  double corner_long_m = 3.0;   // m, free reach of both arms of a corner
  double corner_short_m = 1.5;  // m, free reach toward the wall closing a corner

  bool IsValid(std::string* error) const;
};

struct RadarRunStats {
  size_t radar_frames = 0;
  size_t frames_with_points = 0;       // frames with at least one point (ghost fractions)
  size_t corner_frames = 0;            // corner frames with at least one point
  size_t lidar_scans = 0;
  double points_per_frame_median = 0;  // over all radar frames
  double ghost_fraction_median = 0;    // ghosts / points per frame, over frames with points
  double ghost_fraction_p95 = 0;       // 95th percentile of the same
  double ghost_fraction_corners_p95 = std::numeric_limits<double>::quiet_NaN();  // NaN: no
                                       // truth map or no corner frames
  double ghost_fraction_max = 0;       // the worst frame (the paper: over 75 % at corners)
  double frames_over_75pct_ghosts = 0; // share of the frames with points whose fraction > 0.75
  double lidar_radar_point_ratio = std::numeric_limits<double>::quiet_NaN();  // mean lidar points
                                       // per scan / mean radar points per frame; NaN without both

  std::string ToString() const;
  std::string ToJson() const;  // one object; NaN written as null
};

// The p-th percentile (0..100) of `values`, linear interpolation between closest ranks
// (x[(n - 1) p / 100]); NaN for no values.
double Percentile(std::vector<double> values, double p);

// Free reach (m) from `xy` along the unit `direction` on `truth`, at most `limit_m`.
double FreeReach(const RosMap& truth, const Eigen::Vector2d& xy, const Eigen::Vector2d& direction,
                 double limit_m);

// Whether `xy` is a corner by the definition above.
bool IsCornerPosition(const RosMap& truth, const Eigen::Vector2d& xy,
                      const RadarRunStatsOptions& options = {});

// The statistics of `run`. `truth` (may be null: no corner statistic) is the scene's ground
// truth; a radar frame's position is the truth pose nearest in time composed with the radar's
// extrinsic. InputError (naming the option) for invalid options.
RadarRunStats ComputeRadarRunStats(const RecordingReader& run, const RosMap* truth,
                                   const RadarRunStatsOptions& options = {});

}  // namespace millimap
