#pragma once
// A map scored against the truth, accuracy and coverage apart (`millimap evaluate`;
// mapping/map_evaluation.h), and gated.
//
// With a run, the observed region is ray-cast from the run's true sensor poses on the truth
// (mapping/visible_truth.h): the true surfaces the sensor could have seen. The truth is the
// run's scene rasterised at `truth_resolution` (or `truth_path`); the map is `map_path`, or the
// run's `sensor` stream mapped with `poses`. Without a run, the region is the whole truth (its
// faces with `visible_truth`). A map of another resolution than the truth's is resampled onto
// the truth's grid, and the score says so.

#include <cstdint>
#include <string>
#include <vector>

#include "mapping/map_evaluation.h"
#include "sim/core/json.h"
#include "tools/pipeline/evaluation_gates.h"

namespace millimap::pipeline {

struct MapScoringOptions {
  std::string run;                // Recording; empty: `map_path` against `truth_path` alone
  std::string sensor = "lidar";   // with a run: the sensor whose view (and map) is scored
  std::string map_path;           // map_server YAML; with a run, empty: the run's sensor mapped
  std::string poses = "odom";     // with a run and no map: the poses it is mapped with
  std::string truth_path;         // map_server YAML; with a run, empty: its scene rasterised
  double truth_resolution = 0.1;  // m, milliMap's grid (Lu et al. 2020)
  bool visible_truth = false;     // without a run: the truth's faces only
  bool allow_incomplete = false;  // accept a run whose writer did not finish
  std::vector<double> taus{0.1, 0.2};  // F-score tolerances, m; the gates read the first
  EvaluationGates gates;
  int threads = 1;  // casting the observed region (same result)
};

struct MapScore {
  mapping::MapEvaluation evaluation;
  std::string map_source;    // the map's path, or how it was made from the run
  std::string truth_source;  // the truth's path or the run's scene
  uint64_t seed = 0;         // the run's
  std::string failures;      // EvaluationGates::Failures; "" when every gate holds
  bool Passed() const { return failures.empty(); }
};

// InputError for a run without true poses or without the sensor asked for, a bad map, or no run
// without both a map and a truth.
MapScore ScoreMap(const MapScoringOptions& options);

// The score as `evaluate --json` prints it: map, truth (run, sensor), the figures, the verdict
// and the provenance.
Json MapScoreJson(const MapScoringOptions& options, const MapScore& score);

}  // namespace millimap::pipeline
