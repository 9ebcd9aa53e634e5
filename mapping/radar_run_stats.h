#pragma once
// Statistics of the radar stream of a Recording (`millimap radar stats`): points per frame,
// ghost fractions (all frames, and frames taken at corridor corners) by both labels of
// sim/recording/README.md (is_ghost from the paths, ghost_geometric from the scene), and how much
// sparser the radar is than the lidar. Imported real data has no ghost labels: its ghost figures
// are NaN (null in JSON), not 0.
//
// Corner frames, on the scene's ground-truth raster (free / occupied / unknown cells). A frame is
// taken at a corner when either
// - the route turns a corridor corner there: the direction of travel over the `turn_window_m` of
//   route before the frame and the one after it differ by `turn_min_deg` to 180 - turn_min_deg
//   (a turn, not a U-turn), and both arms are corridors: across the direction of travel, the
//   free space at the route `turn_window_m` back and ahead is at most 2 corner_short_m wide; or
// - the place is a corner: the free space around the radar's position reaches at least
//   `corner_long_m` in two perpendicular directions and at most `corner_short_m` in at least one
//   of the other two, for one of two sets of four directions 90 degrees apart (along the map
//   axes, and rotated by 45 degrees). A straight corridor (long only in two opposite directions)
//   and an open room (long in all four) are not corners; an L-bend, a T-junction or a room's
//   corner are.
// The route is the truth poses' positions; a turn cut across a wide bend, or one the robot makes
// off the bend's centre, is found by the first test where the second misses it. Free space is
// walked from a position in steps of half a cell and ends at the first cell that is not free
// (occupied, unknown or off the map).

#include <Eigen/Core>

#include <limits>
#include <string>
#include <vector>

#include "sim/core/ros_map.h"
#include "sim/recording/recording_reader.h"

namespace millimap::mapping {

struct RadarRunStatsOptions {
  double corner_long_m = 3.0;   // m, free reach of both arms of a corner
  double corner_short_m = 1.5;  // m, free reach toward the wall closing a corner
  double turn_min_deg = 45;     // deg, a turn of the route at least this sharp
  double turn_window_m = 1.0;   // m of route before and after a frame for its turn

  bool IsValid(std::string* error) const;
};

// Ghost fractions (ghosts / points per frame, over the frames with points) by one label.
struct GhostFractions {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double median = kNaN;
  double p95 = kNaN;           // 95th percentile
  double corners_p95 = kNaN;   // of the corner frames; NaN: no truth map or no corner frames
  double max = kNaN;           // the worst frame (the paper: over 75 % at corners)
  double over_75pct = kNaN;    // share of the frames whose fraction > 0.75
};

struct RadarRunStats {
  size_t radar_frames = 0;
  size_t frames_with_points = 0;       // frames with at least one point (ghost fractions)
  size_t corner_frames = 0;            // corner frames with at least one point
  size_t lidar_scans = 0;
  double points_per_frame_median = 0;  // over all radar frames
  GhostFractions ghosts;               // by is_ghost (from the paths)
  GhostFractions geometric_ghosts;     // by ghost_geometric; NaN when the recording lacks it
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
// Whether the route of `poses` (time order) turns a corridor corner at pose `index`.
bool RouteTurnsACorridorCorner(const RosMap& truth, const std::vector<PoseStamped>& poses,
                               size_t index, const RadarRunStatsOptions& options = {});

// The statistics of `run`. `truth` (may be null: no corner statistic) is the scene's ground
// truth; a radar frame's position is the truth pose nearest in time composed with the radar's
// extrinsic. InputError (naming the option) for invalid options.
RadarRunStats ComputeRadarRunStats(const RecordingReader& run, const RosMap* truth,
                                   const RadarRunStatsOptions& options = {});

}  // namespace millimap::mapping
