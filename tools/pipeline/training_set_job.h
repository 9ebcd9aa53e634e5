#pragma once
// A pix2pixHD training set written from recorded runs (`millimap dataset`, and the training sets
// of `bench dataset` and `experiment reconstruction`): each run mapped (the radar map and
// trajectory as input A, the lidar map as target B, the true map beside them;
// mapping/dataset/dataset_runs.h), its lidar target checked against the truth and its odometry
// drift against a tolerance (logged, with a warning per run past it), then the augmented pairs
// written (mapping/dataset/dataset_writer.h; layout in mapping/dataset/README.md).

#include <cstddef>
#include <string>
#include <vector>

#include "mapping/dataset/dataset_runs.h"
#include "mapping/dataset/dataset_writer.h"
#include "mapping/dataset/run_agreement.h"
#include "mapping/dataset/shard_spec.h"

namespace millimap::pipeline {

struct TrainingSetOptions {
  std::vector<std::string> runs;       // Recording folders
  std::string out;                     // dataset folder
  mapping::DatasetRunOptions mapping;  // poses, grid, truth, threads for the maps
  mapping::DatasetOptions dataset;     // augmentations, seed, split, threads, pair cap
  size_t target_pairs = 0;        // above 0: augmentations chosen to write at least this many pairs
  mapping::ShardSpec shard;       // this job's share of the pairs
  mapping::DriftTolerance drift;  // odometry drift warned about
  std::string label = "dataset";  // names the progress line
};

struct TrainingSet {
  std::vector<mapping::DatasetRun> runs;  // as mapped
  mapping::DatasetResult result;
  int augmentations = 0;          // copies per tile, as chosen
  double map_s = 0, write_s = 0;  // wall seconds of the two phases
};

// Logs the result and what is left to do (LogDatasetCompletion). InputError naming the option
// for invalid options or a run that cannot be mapped.
TrainingSet WriteTrainingSet(const TrainingSetOptions& options);

// What is left to do after a dataset job that wrote `out`: run it again when it stopped at its
// pair cap (`complete` false: a warning), or merge the shards when it was one of several;
// nothing for a whole, complete set.
void LogDatasetCompletion(const std::string& out, bool complete, const mapping::ShardSpec& shard);

}  // namespace millimap::pipeline
