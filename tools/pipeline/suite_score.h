#pragma once
// A user's maps of a suite's runs scored (`millimap suite score`): MAPS_DIR/<run id>.yaml, one
// per run, any resolution (resampled onto the truth's grid, and said so), scored as `evaluate
// --run` scores, over the observed region the suite froze for the sensor the maps were made
// from, beside the golden figures of our raw radar and lidar maps of the same runs
// (tools/pipeline/suite_manifest.h), and gated.

#include <string>
#include <vector>

#include "mapping/map_evaluation.h"
#include "sim/core/json.h"
#include "tools/pipeline/evaluation_gates.h"
#include "tools/pipeline/suite_manifest.h"

namespace millimap::pipeline {

struct SuiteScoreOptions {
  std::string suite;             // suite folder (suite export's out)
  std::string maps;              // folder of <run id>.yaml
  std::string sensor = "radar";  // "radar" or "lidar": whose observed region is scored
  EvaluationGates gates;         // judged at the suite's first tolerance
};

struct SuiteRunScore {
  std::string run, map;  // run id, map path
  mapping::MapEvaluation evaluation;
  double golden_radar_fscore = 0, golden_lidar_fscore = 0;  // at the gate's tolerance; NaN: none
  std::string failures;                                     // "" when the gates hold
};

struct SuiteScoreResult {
  SuiteManifest manifest;
  double gate_tau_m = 0.1;  // the suite's first tolerance, the F-score the gates read
  std::vector<SuiteRunScore> runs;
  std::string failures;  // " [run] ..." per failed run; "" when all pass
  bool Passed() const { return failures.empty(); }
};

// Scores every run's map. InputError naming the file for a missing map (checked for all runs
// before any is scored), a run without a region for the sensor, or a map that does not load.
SuiteScoreResult ScoreSuite(const SuiteScoreOptions& options);

// The result as one JSON object: the suite and its provenance, each run's scores with the golden
// figures and its verdict, the overall verdict and this scoring's provenance.
Json SuiteScoreJson(const SuiteScoreOptions& options, const SuiteScoreResult& result);

}  // namespace millimap::pipeline
