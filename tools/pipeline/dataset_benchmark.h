#pragma once
// A training set end to end from the scene, timed by phase (`millimap bench dataset`),
// as the paper's is built (Lu et al. 2020: 12,000 augmented pairs from a few floors):
//   generate  a building (`scene generate`: office style, 4 floors by default);
//   simulate  a robot run on each floor (coverage route, radar and lidar, wheel odometry, in
//             the chosen smoke; `simulate`), frames computed `threads` at a time;
//   map       the radar and lidar grid of each run and its true raster (`dataset`'s mapping,
//             mapping/dataset/dataset_runs.h), runs `threads` at a time;
//   write     the augmented pairs in the pix2pixHD layout (`dataset --target-pairs`).
// The folder the phases write (building, runs, dataset) is `work`, kept; without it a
// temporary folder, removed at the end.

#include <cstddef>
#include <cstdint>
#include <string>

#include "sim/scene/generator/generator_options.h"

namespace millimap::pipeline {

struct DatasetBenchmarkOptions {
  BuildingStyle style = BuildingStyle::kOffice;
  int floors = 4;
  uint64_t seed = 1;
  size_t pairs = 12000;         // target pair count (at least this many are written)
  double duration_s = 0;        // simulated seconds per floor; 0: the whole coverage route
  std::string smoke = "clear";  // as `simulate --smoke`
  std::string poses = "odom";   // "odom" or "truth": the poses the maps use
  int threads = 1;
  std::string work;  // empty: a temporary folder, removed at the end
};

struct DatasetBenchmark {
  size_t radar_frames = 0, lidar_scans = 0, pairs = 0;
  int augmentations = 0;                                          // augmented copies per tile
  double generate_s = 0, simulate_s = 0, map_s = 0, write_s = 0;  // wall seconds
  double total_s() const { return generate_s + simulate_s + map_s + write_s; }
};

// InputError for invalid options (a floor count the generator rejects, a bad smoke or poses).
DatasetBenchmark RunDatasetBenchmark(const DatasetBenchmarkOptions& options);

}  // namespace millimap::pipeline
