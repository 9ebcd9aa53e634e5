#include "mapping/localization/localization_trials.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "mapping/radar_run_stats.h"
#include "mapping/recording_mapper.h"
#include "mapping/sensor_track.h"
#include "sim/core/error.h"
#include "sim/core/parallel_for.h"
#include "sim/core/random.h"

namespace millimap::mapping {
namespace {

// One usable radar frame: both body poses at its time and its points in the sensor frame.
struct Frame {
  double time = 0;  // s
  Pose2 truth, odometry;
  std::vector<Eigen::Vector2d> points;
};

Pose2 ToPose2(const Eigen::Isometry3d& pose) {
  return {pose.translation().x(), pose.translation().y(), PlanarYaw(pose)};
}

Eigen::Isometry2d ToIsometry(const Pose2& p) {
  Eigen::Isometry2d t = Eigen::Isometry2d::Identity();
  t.translation() = Eigen::Vector2d(p.x, p.y);
  t.linear() = Eigen::Rotation2Dd(p.yaw).toRotationMatrix();
  return t;
}

std::vector<Frame> LoadFrames(const RecordingReader& run, double tolerance) {
  const std::vector<SensorTrackEntry> truth =
      SensorTrack(run, MapSensor::kRadar, PoseSource::kTruth, tolerance);
  RequireSensorAndPoses(run, MapSensor::kRadar, PoseSource::kOdometry);
  std::vector<Frame> frames;
  frames.reserve(truth.size());
  for (const SensorTrackEntry& e : truth) {
    Eigen::Isometry3d body_truth, body_odom;
    if (!InterpolatePose(run.truth_poses(), e.time, tolerance, &body_truth) ||
        !InterpolatePose(run.odom_poses(), e.time, tolerance, &body_odom)) {
      continue;
    }
    Frame f;
    f.time = e.time;
    f.truth = ToPose2(body_truth);
    f.odometry = ToPose2(body_odom);
    for (const RadarPoint& p : run.ReadRadar(e.frame).points) f.points.emplace_back(p.x, p.y);
    frames.push_back(std::move(f));
  }
  return frames;
}

double Mean(const std::vector<double>& v) {
  return v.empty() ? 0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

// The scan of frame i: its points, with those of up to frames_per_scan - 1 earlier frames
// brought into its sensor frame through the odometry.
RangeScan ScanAt(const std::vector<Frame>& frames, size_t first, size_t i,
                 const Pose2& sensor_in_body, const LocalizationTrialOptions& o) {
  const Eigen::Isometry2d extrinsic = ToIsometry(sensor_in_body);
  const Eigen::Isometry2d to_newest =
      (ToIsometry(frames[i].odometry) * extrinsic).inverse();
  std::vector<Eigen::Vector2d> points;
  const size_t oldest = i + 1 >= first + static_cast<size_t>(o.frames_per_scan)
                            ? i + 1 - static_cast<size_t>(o.frames_per_scan)
                            : first;
  for (size_t j = oldest; j <= i; ++j) {
    const Eigen::Isometry2d to_world = ToIsometry(frames[j].odometry) * extrinsic;
    const Eigen::Isometry2d to_sensor = to_newest * to_world;
    for (const Eigen::Vector2d& p : frames[j].points) points.push_back(to_sensor * p);
  }
  return RadarPointsToScan(points, o.scan);
}

LocalizationTrial RunTrial(const LikelihoodField& field, const std::vector<Frame>& frames,
                           const AmclOptions& amcl, const LocalizationTrialOptions& o, int k) {
  Random rng(o.seed, static_cast<uint64_t>(k));
  const int last_start = static_cast<int>(frames.size()) - o.frames;
  LocalizationTrial t;
  t.start_frame = static_cast<size_t>(rng.UniformInt(0, last_start));
  t.end_frame = t.start_frame + static_cast<size_t>(o.frames) - 1;
  t.start_time = frames[t.start_frame].time;
  const Pose2& start = frames[t.start_frame].truth;
  t.initial_belief = {start.x + rng.Normal(0, o.initial_sigma.x()),
                      start.y + rng.Normal(0, o.initial_sigma.y()),
                      AngleDiff(start.yaw + rng.Normal(0, o.initial_sigma.z()), 0.0)};
  t.initial_error_m = std::hypot(t.initial_belief.x - start.x, t.initial_belief.y - start.y);
  AmclFilter filter(field, amcl, rng.NextU64());
  filter.Initialize(t.initial_belief, o.initial_sigma);
  double returns = 0;
  for (size_t i = t.start_frame; i <= t.end_frame; ++i) {
    const RangeScan scan = ScanAt(frames, t.start_frame, i, amcl.sensor_in_body, o);
    returns += static_cast<double>(scan.Returns());
    filter.Update(frames[i].odometry, scan);
  }
  t.mean_returns = returns / o.frames;
  t.truth = frames[t.end_frame].truth;
  t.estimate = filter.Estimate();
  t.translation_error_m = std::hypot(t.estimate.x - t.truth.x, t.estimate.y - t.truth.y);
  t.orientation_error_rad = std::abs(AngleDiff(t.estimate.yaw, t.truth.yaw));
  t.updates = filter.updates();
  t.particles = filter.particle_count();
  return t;
}

}  // namespace

bool LocalizationTrialOptions::IsValid(std::string* error) const {
  auto fail = [error](const char* what) {
    if (error != nullptr) *error = what;
    return false;
  };
  if (trials < 1) return fail("trials: expected at least 1");
  if (frames < 1) return fail("frames: expected at least 1");
  if (frames_per_scan < 1) return fail("frames_per_scan: expected at least 1");
  if (!(initial_sigma.minCoeff() >= 0)) return fail("initial_sigma: expected >= 0");
  if (threads < 1) return fail("threads: expected at least 1");
  return amcl.IsValid(error) && scan.IsValid(error);
}

std::string LocalizationReport::ToString() const {
  std::ostringstream s;
  s << "LocalizationReport{" << trials.size() << " trials on " << radar_frames
    << " frames: translation mean " << mean_translation_m << " m, median "
    << median_translation_m << " m; orientation mean " << mean_orientation_rad
    << " rad, median " << median_orientation_rad << " rad}";
  return s.str();
}

LocalizationReport RunLocalizationTrials(const LikelihoodField& field, const RecordingReader& run,
                                         const LocalizationTrialOptions& options) {
  std::string error;
  RequireInput(options.IsValid(&error), "localisation options", error);
  const std::vector<Frame> frames = LoadFrames(run, 0.05);
  RequireInput(frames.size() >= static_cast<size_t>(options.frames), run.directory(),
               "the run has " + std::to_string(frames.size()) +
                   " radar frames with both poses; a trial needs " +
                   std::to_string(options.frames));
  AmclOptions amcl = options.amcl;
  amcl.sensor_in_body = ToPose2(run.header().radar.extrinsic.Isometry());

  LocalizationReport report;
  report.radar_frames = frames.size();
  report.trials.resize(static_cast<size_t>(options.trials));
  ParallelFor(0, report.trials.size(), options.threads, [&](size_t k) {
    report.trials[k] = RunTrial(field, frames, amcl, options, static_cast<int>(k));
  });
  std::vector<double> translation, orientation;
  for (const LocalizationTrial& t : report.trials) {
    translation.push_back(t.translation_error_m);
    orientation.push_back(t.orientation_error_rad);
  }
  report.mean_translation_m = Mean(translation);
  report.median_translation_m = Percentile(translation, 50);
  report.mean_orientation_rad = Mean(orientation);
  report.median_orientation_rad = Percentile(orientation, 50);
  return report;
}

}  // namespace millimap::mapping
