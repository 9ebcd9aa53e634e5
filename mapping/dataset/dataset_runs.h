#pragma once
// Recorded runs into training-set runs (dataset_run.h), for `millimap dataset` and
// `millimap bench dataset`: per run, the radar map, trajectory and hits (input A) and the lidar
// map (target B) with the chosen poses, and the true map: given ROS maps (one for all runs, or one
// per run), or whatever `scene_truth` makes of the run's scene. The mapping layer knows no
// scenes: the caller supplies that function (tools/config/scene_truth.h rasterises the scene).

#include <functional>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "mapping/dataset/dataset_run.h"
#include "mapping/recording_mapper.h"
#include "sim/recording/recording_reader.h"

namespace millimap::mapping {

// The truth of one run on the lidar map's grid: map_saver pixels (CV_8UC1, the grid's size), its
// glass panes (CV_8UC1, 255 at glass cells; empty: none known) and the floor number of the run's
// scene.
struct RunTruth {
  cv::Mat image;
  cv::Mat glass;
  int floor = 0;
};

// Builds a run's true map on `grid` (the lidar map's), over the lidar's height slice
// [z_min, z_max] m. Throws InputError naming the run when it cannot.
using SceneTruthFunction = std::function<RunTruth(const RecordingReader& run, const RosMap& grid,
                                                  double z_min, double z_max)>;

struct DatasetRunOptions {
  PoseSource poses = PoseSource::kOdometry;  // poses the maps are built with
  double resolution = 0.1;                   // m per cell
  double radar_radius = 6.0;                 // m, radar sensing radius (milliMap, Lu et al. 2020)
  std::vector<std::string> truth;  // ROS map YAMLs: one for all runs, or one per run; empty:
                                   // `scene_truth` of each run
  bool no_truth = false;           // write no truth layer
  // The truth layer: the whole plan, or the part the radar could see or faced (dataset_run.h:
  // LayerRegion), cast from the run's true poses, which it then needs.
  LayerRegion truth_region = LayerRegion::kWhole;
  // The lidar layer (the target B): the same choice, cast from the poses the maps are built with.
  LayerRegion lidar_region = LayerRegion::kWhole;
  int threads = 2;                 // runs mapped at once, one per thread
  IncompleteRuns incomplete = IncompleteRuns::kRefuse;  // runs of interrupted simulations
};

// Maps every run of `dirs` (in parallel, `options.threads` at a time; results in the order
// given), with each run's odometry drift and, when it has a truth, its lidar map's agreement
// with the whole truth (run_agreement.h). `scene_truth` is called when options.truth is empty and
// no_truth is false. Throws InputError naming the run or flag on bad input (a run without the radar
// or lidar stream, truth maps not one or one per run).
std::vector<DatasetRun> BuildDatasetRuns(const std::vector<std::string>& dirs,
                                         const DatasetRunOptions& options,
                                         const SceneTruthFunction& scene_truth);

}  // namespace millimap::mapping
