#include "mapping/radar_run_stats.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>

#include <Eigen/Geometry>

#include "sim/core/error.h"
#include "sim/core/json.h"

namespace millimap {
namespace {

double Median(std::vector<double> values) { return Percentile(std::move(values), 50); }

// Radar position (x, y) in the scene frame: truth pose nearest `time` times the extrinsic.
bool RadarPosition(const RecordingReader& run, double time, Eigen::Vector2d* xy) {
  const std::vector<PoseStamped>& poses = run.truth_poses();
  if (poses.empty()) return false;
  auto it = std::lower_bound(poses.begin(), poses.end(), time,
                             [](const PoseStamped& p, double t) { return p.t < t; });
  if (it == poses.end() || (it != poses.begin() && time - (it - 1)->t < it->t - time)) --it;
  const Eigen::Quaterniond q(it->qw, it->qx, it->qy, it->qz);
  const std::vector<double>& e = run.header().radar.extrinsic;
  const Eigen::Vector3d offset = e.size() >= 3 ? Eigen::Vector3d(e[0], e[1], e[2])
                                               : Eigen::Vector3d::Zero();
  const Eigen::Vector3d p = Eigen::Vector3d(it->x, it->y, it->z) + q.normalized() * offset;
  *xy = p.head<2>();
  return true;
}


}  // namespace

bool RadarRunStatsOptions::IsValid(std::string* error) const {
  if (!(corner_short_m > 0 && corner_long_m > corner_short_m)) {
    if (error != nullptr) *error = "corner_long_m, corner_short_m: expected long > short > 0";
    return false;
  }
  return true;
}

double Percentile(std::vector<double> values, double p) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const double rank = (values.size() - 1) * p / 100.0;
  const size_t lo = static_cast<size_t>(std::floor(rank));
  const size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (rank - lo) * (values[hi] - values[lo]);
}

double FreeReach(const RosMap& truth, const Eigen::Vector2d& xy, const Eigen::Vector2d& direction,
                 double limit_m) {
  const double step = 0.5 * truth.resolution;
  for (double s = 0; s <= limit_m; s += step) {
    const Eigen::Vector2i pixel = truth.WorldToPixel(xy + s * direction);
    if (!truth.Contains(pixel) || truth.Cell(pixel.x(), pixel.y()) != CellState::kFree) return s;
  }
  return limit_m;
}

bool IsCornerPosition(const RosMap& truth, const Eigen::Vector2d& xy,
                      const RadarRunStatsOptions& options) {
  for (double base : {0.0, M_PI / 4}) {
    std::array<double, 4> reach;
    for (int k = 0; k < 4; ++k) {
      const double a = base + k * M_PI / 2;
      reach[k] = FreeReach(truth, xy, Eigen::Vector2d(std::cos(a), std::sin(a)),
                           options.corner_long_m);
    }
    for (int k = 0; k < 4; ++k) {
      const bool arms = reach[k] >= options.corner_long_m && reach[(k + 1) % 4] >= options.corner_long_m;
      const bool closed = std::min(reach[(k + 2) % 4], reach[(k + 3) % 4]) <= options.corner_short_m;
      if (arms && closed) return true;
    }
  }
  return false;
}

RadarRunStats ComputeRadarRunStats(const RecordingReader& run, const RosMap* truth,
                                   const RadarRunStatsOptions& options) {
  std::string error;
  RequireInput(options.IsValid(&error), "radar stats options", error);
  RadarRunStats stats;
  stats.radar_frames = run.num_radar_frames();
  stats.lidar_scans = run.num_lidar_scans();
  std::vector<double> points, ghosts, corner_ghosts;
  double radar_points = 0;
  for (size_t i = 0; i < stats.radar_frames; ++i) {
    const RadarFrame frame = run.ReadRadar(i);
    points.push_back(static_cast<double>(frame.points.size()));
    radar_points += static_cast<double>(frame.points.size());
    if (frame.points.empty()) continue;
    const double n_ghost = static_cast<double>(std::count_if(
        frame.points.begin(), frame.points.end(), [](const RadarPoint& p) { return p.is_ghost; }));
    const double fraction = n_ghost / static_cast<double>(frame.points.size());
    ghosts.push_back(fraction);
    Eigen::Vector2d xy;
    if (truth != nullptr && RadarPosition(run, frame.time, &xy) &&
        IsCornerPosition(*truth, xy, options)) {
      corner_ghosts.push_back(fraction);
    }
  }
  stats.frames_with_points = ghosts.size();
  stats.corner_frames = corner_ghosts.size();
  stats.points_per_frame_median = Median(points);
  stats.ghost_fraction_median = Median(ghosts);
  stats.ghost_fraction_p95 = Percentile(ghosts, 95);
  stats.ghost_fraction_corners_p95 = Percentile(corner_ghosts, 95);
  if (!ghosts.empty()) {
    stats.ghost_fraction_max = *std::max_element(ghosts.begin(), ghosts.end());
    stats.frames_over_75pct_ghosts =
        static_cast<double>(std::count_if(ghosts.begin(), ghosts.end(), [](double g) { return g > 0.75; })) /
        static_cast<double>(ghosts.size());
  }
  // Real data has no ghost labels (no is_ghost field): its ghost figures are unknown, not 0.
  const auto& fields = run.header().radar.fields;
  if (std::none_of(fields.begin(), fields.end(),
                   [](const FieldSpec& f) { return f.name == "is_ghost"; })) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    stats.ghost_fraction_median = stats.ghost_fraction_p95 = stats.ghost_fraction_max = nan;
    stats.ghost_fraction_corners_p95 = stats.frames_over_75pct_ghosts = nan;
  }
  if (stats.lidar_scans > 0 && stats.radar_frames > 0 && radar_points > 0) {
    double lidar_points = 0;
    for (size_t i = 0; i < stats.lidar_scans; ++i) {
      lidar_points += static_cast<double>(run.ReadLidar(i).points.size());
    }
    stats.lidar_radar_point_ratio = (lidar_points / static_cast<double>(stats.lidar_scans)) /
                                    (radar_points / static_cast<double>(stats.radar_frames));
  }
  return stats;
}

std::string RadarRunStats::ToString() const {
  std::ostringstream s;
  s << "radar frames " << radar_frames << " (" << frames_with_points << " with points, "
    << corner_frames << " at corners), lidar scans " << lidar_scans << "\n"
    << "points per frame (median) " << points_per_frame_median << "\n"
    << "ghost fraction median " << ghost_fraction_median << ", p95 " << ghost_fraction_p95
    << ", p95 at corners " << ghost_fraction_corners_p95 << ", max " << ghost_fraction_max
    << ", frames over 0.75 " << frames_over_75pct_ghosts << "\n"
    << "lidar / radar points " << lidar_radar_point_ratio;
  return s.str();
}

std::string RadarRunStats::ToJson() const {
  const Json json = {{"radar_frames", radar_frames},
                     {"frames_with_points", frames_with_points},
                     {"corner_frames", corner_frames},
                     {"lidar_scans", lidar_scans},
                     {"points_per_frame_median", points_per_frame_median},
                     {"ghost_fraction_median", ghost_fraction_median},
                     {"ghost_fraction_p95", ghost_fraction_p95},
                     {"ghost_fraction_corners_p95", ghost_fraction_corners_p95},
                     {"ghost_fraction_max", ghost_fraction_max},
                     {"frames_over_75pct_ghosts", frames_over_75pct_ghosts},
                     {"lidar_radar_point_ratio", lidar_radar_point_ratio}};
  return JsonLine(json);
}

}  // namespace millimap
