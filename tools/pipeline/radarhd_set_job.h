#pragma once
// A training set in RadarHD's per-frame layout written from recorded runs (`millimap dataset
// --format radarhd`; layout in mapping/radarhd/radarhd_dataset.h), and a set's statistics
// against those of RadarHD's real training split (`millimap dataset --stats`;
// mapping/radarhd/radarhd_statistics.h).

#include <string>
#include <vector>

#include "mapping/dataset/shard_spec.h"
#include "mapping/radarhd/radarhd_dataset.h"
#include "mapping/radarhd/radarhd_statistics.h"

namespace millimap::pipeline {

struct RadarhdSetOptions {
  std::vector<std::string> runs;           // Recording folders, simulated with radarhd.yaml
  std::string out;                         // dataset folder
  mapping::ShardSpec shard;                // this job's share of the pairs
  mapping::RadarhdDatasetOptions dataset;  // split, held-out test runs, seed, threads, pair cap
};

// Writes the shard's pairs of the runs and then of dataset.test_runs, with a progress line,
// and logs the result and what is left to do (LogDatasetCompletion). InputError naming the
// option for invalid options or a run without the streams the layout needs.
mapping::RadarhdDatasetResult WriteRadarhdSet(const RadarhdSetOptions& options);

struct RadarhdSetStatistics {
  mapping::RadarhdStatistics simulated;  // of the set's pairs
  mapping::RadarhdStatistics real;       // of RadarHD's real training split
  std::string table;                     // the two side by side, in Markdown
};

// Every `every`-th pair of DS/<split> against RadarHD's real training split. InputError naming
// the folder when it holds no pairs or an image of the wrong size.
RadarhdSetStatistics MeasureRadarhdSet(const std::string& dataset, const std::string& split,
                                       int every = 1);

}  // namespace millimap::pipeline
