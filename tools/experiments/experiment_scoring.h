#pragma once
// Scoring the reconstruction experiment's rows on its test maps, and its tables
// (tools/experiments/reconstruction_experiment.h).

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "mapping/dataset/dataset_run.h"
#include "tools/experiments/reconstruction_experiment.h"

namespace millimap::experiments {

struct TestSet {
  std::string name;
  std::vector<std::string> run_dirs;
  std::vector<mapping::DatasetRun> runs;  // radar, lidar and truth on one grid per run
};

struct Score {
  double iou = 0;        // occupied IoU over the whole map (the set's runs pooled)
  double patch_iou = 0;  // mean occupied IoU over the trajectory's patches with a wall
  double l1_dm = 0;      // milliMap's L1 (mapping/metrics.h), mean over the runs
  double chamfer_m = 0;  // mean over the runs
  int patches = 0;
};

struct SetScores {
  Score lidar;  // against the lidar map
  Score truth;  // against the floor-plan truth's visible surface
};

struct RowScores {
  std::string row;
  std::vector<SetScores> sets;  // one per test set, in order
};

// `reference` (CellState raster) with every cell farther than `radius_cells` from each cell
// of `trajectory` (CV_8UC1, non-zero where the radar passed) made unknown: the part of a
// reference that the radar could sense. InputError when the two rasters differ in size.
cv::Mat WithinRadarReach(const cv::Mat& reference, const cv::Mat& trajectory, double radius_cells);

// `row`'s maps of every test run (the raw radar grid, line fitting, or the network in
// `model_dir` along the trajectory), scored; each map is also written as
// out/maps/<set>/<row>.png. The references count within the radar's sensing radius of the
// route (WithinRadarReach, mapping::DatasetRunOptions::radar_radius), as `evaluate` scores a
// map over the region its sensor saw: the lidar's walls beyond the radar's reach are no misses.
RowScores ScoreRow(const ExperimentRow& row, const std::string& model_dir,
                   const std::vector<TestSet>& tests, const std::string& out);

// `name` with every character but letters and digits replaced by '_' (file names).
std::string Slug(const std::string& name);

// out/reconstruction.csv (one line per row, test set and reference) and
// out/reconstruction.md (one table per test set), written atomically.
void WriteExperimentTables(const ExperimentPlan& plan, const std::vector<RowScores>& rows,
                           const std::vector<TestSet>& tests);

}  // namespace millimap::experiments
