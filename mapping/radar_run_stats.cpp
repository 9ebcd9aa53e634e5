#include "mapping/radar_run_stats.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "sim/core/error.h"
#include "sim/core/json.h"

namespace millimap::mapping {
namespace {

double Median(std::vector<double> values) { return Percentile(std::move(values), 50); }

// Index of the truth pose nearest `time`; false without poses.
bool NearestPose(const std::vector<PoseStamped>& poses, double time, size_t* index) {
  if (poses.empty()) return false;
  auto it = std::lower_bound(poses.begin(), poses.end(), time,
                             [](const PoseStamped& p, double t) { return p.t < t; });
  if (it == poses.end() || (it != poses.begin() && time - (it - 1)->t < it->t - time)) --it;
  *index = static_cast<size_t>(it - poses.begin());
  return true;
}

// Radar position (x, y) in the scene frame: truth pose `index` times the extrinsic.
Eigen::Vector2d RadarPosition(const RecordingReader& run, size_t index) {
  const PoseStamped* it = &run.truth_poses()[index];
  const Eigen::Quaterniond q(it->qw, it->qx, it->qy, it->qz);
  const Eigen::Vector3d& offset = run.header().radar.extrinsic.translation();
  const Eigen::Vector3d p = Eigen::Vector3d(it->x, it->y, it->z) + q.normalized() * offset;
  return p.head<2>();
}

// The route position `length_m` of travel before (step -1) or after (+1) pose `index`.
bool AlongRoute(const std::vector<PoseStamped>& poses, size_t index, int step, double length_m,
                Eigen::Vector2d* out) {
  Eigen::Vector2d last(poses[index].x, poses[index].y);
  double length = 0;
  for (long j = static_cast<long>(index) + step; j >= 0 && j < static_cast<long>(poses.size());
       j += step) {
    const Eigen::Vector2d q(poses[j].x, poses[j].y);
    length += (q - last).norm();
    last = q;
    if (length >= length_m) {
      *out = q;
      return true;
    }
  }
  return false;
}

GhostFractions Fractions(const std::vector<double>& frames, const std::vector<double>& corners) {
  GhostFractions f;
  if (frames.empty()) return f;
  f.median = Median(frames);
  f.p95 = Percentile(frames, 95);
  f.corners_p95 = Percentile(corners, 95);
  f.max = *std::max_element(frames.begin(), frames.end());
  f.over_75pct = static_cast<double>(std::count_if(frames.begin(), frames.end(),
                                                   [](double g) { return g > 0.75; })) /
                 static_cast<double>(frames.size());
  return f;
}

}  // namespace

bool RadarRunStatsOptions::IsValid(std::string* error) const {
  if (!(corner_short_m > 0 && corner_long_m > corner_short_m)) {
    if (error != nullptr) *error = "corner_long_m, corner_short_m: expected long > short > 0";
    return false;
  }
  if (!(turn_min_deg > 0 && turn_min_deg < 90) || !(turn_window_m > 0)) {
    if (error != nullptr) *error = "turn_min_deg, turn_window_m: expected in (0, 90) deg and > 0 m";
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
      reach[k] =
          FreeReach(truth, xy, Eigen::Vector2d(std::cos(a), std::sin(a)), options.corner_long_m);
    }
    for (int k = 0; k < 4; ++k) {
      const bool arms =
          reach[k] >= options.corner_long_m && reach[(k + 1) % 4] >= options.corner_long_m;
      const bool closed =
          std::min(reach[(k + 2) % 4], reach[(k + 3) % 4]) <= options.corner_short_m;
      if (arms && closed) return true;
    }
  }
  return false;
}

bool RouteTurnsACorridorCorner(const RosMap& truth, const std::vector<PoseStamped>& poses,
                               size_t index, const RadarRunStatsOptions& options) {
  const Eigen::Vector2d p(poses[index].x, poses[index].y);
  Eigen::Vector2d back, ahead;
  if (!AlongRoute(poses, index, -1, options.turn_window_m, &back) ||
      !AlongRoute(poses, index, +1, options.turn_window_m, &ahead)) {
    return false;
  }
  const Eigen::Vector2d in = (p - back).normalized(), out = (ahead - p).normalized();
  const double turn = std::acos(std::clamp(in.dot(out), -1.0, 1.0)) * 180 / M_PI;
  if (turn < options.turn_min_deg || turn > 180 - options.turn_min_deg) return false;
  // Both arms corridors: narrow across the direction of travel.
  const double limit = 2 * options.corner_short_m;
  auto width_across = [&](const Eigen::Vector2d& at, const Eigen::Vector2d& d) {
    const Eigen::Vector2d across(-d.y(), d.x());
    return FreeReach(truth, at, across, limit) + FreeReach(truth, at, -across, limit);
  };
  return width_across(back, in) <= limit && width_across(ahead, out) <= limit;
}

RadarRunStats ComputeRadarRunStats(const RecordingReader& run, const RosMap* truth,
                                   const RadarRunStatsOptions& options) {
  std::string error;
  RequireInput(options.IsValid(&error), "radar stats options", error);
  RadarRunStats stats;
  stats.radar_frames = run.num_radar_frames();
  stats.lidar_scans = run.num_lidar_scans();
  const std::vector<FieldSpec>& fields = run.header().radar.fields;
  auto has_field = [&fields](const char* name) {
    return std::any_of(fields.begin(), fields.end(),
                       [name](const FieldSpec& f) { return f.name == name; });
  };
  std::vector<double> points, ghosts, corner_ghosts, geometric, corner_geometric;
  double radar_points = 0;
  auto fraction_of = [](const RadarFrame& frame, auto&& is_ghost) {
    return static_cast<double>(std::count_if(frame.points.begin(), frame.points.end(), is_ghost)) /
           static_cast<double>(frame.points.size());
  };
  for (size_t i = 0; i < stats.radar_frames; ++i) {
    const RadarFrame frame = run.ReadRadar(i);
    points.push_back(static_cast<double>(frame.points.size()));
    radar_points += static_cast<double>(frame.points.size());
    if (frame.points.empty()) continue;
    const double fraction = fraction_of(frame, [](const RadarPoint& p) { return p.is_ghost; });
    const double geometric_fraction =
        fraction_of(frame, [](const RadarPoint& p) { return p.is_geometric_ghost; });
    ghosts.push_back(fraction);
    geometric.push_back(geometric_fraction);
    size_t pose = 0;
    if (truth != nullptr && NearestPose(run.truth_poses(), frame.time, &pose) &&
        (RouteTurnsACorridorCorner(*truth, run.truth_poses(), pose, options) ||
         IsCornerPosition(*truth, RadarPosition(run, pose), options))) {
      corner_ghosts.push_back(fraction);
      corner_geometric.push_back(geometric_fraction);
    }
  }
  stats.frames_with_points = ghosts.size();
  stats.corner_frames = corner_ghosts.size();
  stats.points_per_frame_median = Median(points);
  // Real data has no ghost labels: a figure whose field the recording lacks stays NaN, not 0.
  if (has_field("is_ghost")) stats.ghosts = Fractions(ghosts, corner_ghosts);
  if (has_field("ghost_geometric")) stats.geometric_ghosts = Fractions(geometric, corner_geometric);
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
    << "points per frame (median) " << points_per_frame_median << "\n";
  for (const auto& [name, f] : {std::pair<const char*, const GhostFractions*>{"paths", &ghosts},
                                {"geometric", &geometric_ghosts}}) {
    s << "ghost fraction (" << name << ") median " << f->median << ", p95 " << f->p95
      << ", p95 at corners " << f->corners_p95 << ", max " << f->max << ", frames over 0.75 "
      << f->over_75pct << "\n";
  }
  s << "lidar / radar points " << lidar_radar_point_ratio;
  return s.str();
}

std::string RadarRunStats::ToJson() const {
  const Json json = {{"radar_frames", radar_frames},
                     {"frames_with_points", frames_with_points},
                     {"corner_frames", corner_frames},
                     {"lidar_scans", lidar_scans},
                     {"points_per_frame_median", points_per_frame_median},
                     {"ghost_fraction_median", ghosts.median},
                     {"ghost_fraction_p95", ghosts.p95},
                     {"ghost_fraction_corners_p95", ghosts.corners_p95},
                     {"ghost_fraction_max", ghosts.max},
                     {"frames_over_75pct_ghosts", ghosts.over_75pct},
                     {"geometric_ghost_fraction_median", geometric_ghosts.median},
                     {"geometric_ghost_fraction_p95", geometric_ghosts.p95},
                     {"geometric_ghost_fraction_corners_p95", geometric_ghosts.corners_p95},
                     {"geometric_ghost_fraction_max", geometric_ghosts.max},
                     {"geometric_frames_over_75pct_ghosts", geometric_ghosts.over_75pct},
                     {"lidar_radar_point_ratio", lidar_radar_point_ratio}};
  return JsonLine(json);
}

}  // namespace millimap::mapping
