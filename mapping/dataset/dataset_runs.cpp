#include "mapping/dataset/dataset_runs.h"

#include "mapping/map_evaluation.h"
#include "mapping/sensor_track.h"
#include "mapping/visible_truth.h"
#include "sim/core/error.h"
#include "sim/core/parallel_for.h"
#include "sim/core/progress.h"
#include "sim/core/ros_map_io.h"

namespace millimap::mapping {
namespace {

// The part of `layer` (pixels on the run's grid, in the frame of `poses`) that the run's radar
// could see from those poses, as map_saver pixels (dataset_run.h: LayerRegion::kRadarView).
cv::Mat RadarViewOf(const RecordingReader& reader, const DatasetRun& run, const cv::Mat& layer,
                    const cv::Mat& glass, PoseSource poses, const RecordingMapOptions& options) {
  RosMap grid = run.lidar;
  grid.image = layer;
  const ObservedRegion region =
      ComputeObservedRegion(grid, glass, PosesOf(SensorTrack(reader, MapSensor::kRadar, poses)),
                            ViewOf(MapSensor::kRadar, options));
  return RegionMap(grid, region).image;
}

// `layer` within the radar's field of view from `poses`, unknown beyond (LayerRegion::
// kRadarFootprint): the view cast on a grid free everywhere, where no ray stops.
cv::Mat RadarFootprintOf(const RecordingReader& reader, const DatasetRun& run, const cv::Mat& layer,
                         PoseSource poses, const RecordingMapOptions& options) {
  const cv::Mat all_free(layer.size(), CV_8UC1, cv::Scalar(kFreePixel));
  const cv::Mat footprint = RadarViewOf(reader, run, all_free, cv::Mat(), poses, options);
  cv::Mat out = layer.clone();
  out.setTo(kUnknownPixel, footprint == kUnknownPixel);
  return out;
}

// The lidar layer cut as the flags ask.
void CutLidarLayer(const RecordingReader& reader, const DatasetRunOptions& flags,
                   const RecordingMapOptions& options, DatasetRun* run) {
  if (flags.lidar_region == LayerRegion::kRadarView) {
    run->lidar.image = RadarViewOf(reader, *run, run->lidar.image, cv::Mat(), flags.poses, options);
  } else if (flags.lidar_region == LayerRegion::kRadarFootprint) {
    run->lidar.image = RadarFootprintOf(reader, *run, run->lidar.image, flags.poses, options);
  }
  run->lidar_region = flags.lidar_region;
}

DatasetRun BuildRun(const std::string& dir, const DatasetRunOptions& flags, size_t index,
                    const SceneTruthFunction& scene_truth) {
  const RecordingReader reader = RecordingReader::Open(dir, flags.incomplete);
  RecordingMapOptions options;
  options.poses = flags.poses;
  options.resolution = flags.resolution;
  options.radar_sensing_radius = flags.radar_radius;
  options.sensor = MapSensor::kRadar;
  const RecordingMap radar = MapRecording(reader, options);
  options.sensor = MapSensor::kLidar;
  const RecordingMap lidar = MapRecording(reader, options);
  DatasetRun run = MakeDatasetRun(RunNameFromPath(dir), radar, lidar);
  const RecordingHeader& header = reader.header();
  run.scene = header.scene;
  run.seed = header.seed;
  run.smoke_extinction_per_m = header.smoke_extinction_per_m;
  run.odometry_drift = MeasureOdometryDrift(reader.truth_poses(), reader.odom_poses());
  options.sensor = MapSensor::kRadar;
  if (flags.no_truth) {
    CutLidarLayer(reader, flags, options, &run);
    return run;
  }
  cv::Mat glass;
  if (!flags.truth.empty()) {
    const std::string& path = flags.truth.size() == 1 ? flags.truth[0] : flags.truth.at(index);
    SetTruth(LoadRosMap(path), path, &run);
  } else {
    const RunTruth truth =
        scene_truth(reader, run.lidar, options.lidar_z_min, options.lidar_z_max);
    run.truth = truth.image;
    glass = truth.glass;
    run.floor = truth.floor;
  }
  run.lidar_agreement = LidarAgreement(run.lidar.image, run.truth, run.lidar.resolution);
  if (flags.truth_region == LayerRegion::kRadarView) {
    run.truth = RadarViewOf(reader, run, run.truth, glass, PoseSource::kTruth, options);
  } else if (flags.truth_region == LayerRegion::kRadarFootprint) {
    run.truth = RadarFootprintOf(reader, run, run.truth, PoseSource::kTruth, options);
  }
  run.truth_region = flags.truth_region;
  CutLidarLayer(reader, flags, options, &run);  // after its agreement with the whole truth
  return run;
}

}  // namespace

std::vector<DatasetRun> BuildDatasetRuns(const std::vector<std::string>& dirs,
                                         const DatasetRunOptions& options,
                                         const SceneTruthFunction& scene_truth) {
  RequireInput(
      options.truth.empty() || options.truth.size() == 1 || options.truth.size() == dirs.size(),
      "--truth", "expected one map for all runs or one per run");
  RequireInput(!(options.no_truth && !options.truth.empty()), "--no-truth",
               "cannot be combined with --truth");
  RequireInput(!(options.no_truth && options.truth_region != LayerRegion::kWhole), "--truth-region",
               "cannot be combined with --no-truth");
  std::vector<DatasetRun> runs(dirs.size());
  Progress progress("dataset: mapping runs", dirs.size());
  ParallelFor(0, dirs.size(), options.threads, [&](size_t i) {
    runs[i] = BuildRun(dirs[i], options, i, scene_truth);
    progress.Advance();
  });
  progress.Finish();
  return runs;
}

}  // namespace millimap::mapping
