#pragma once
// The smoke stress test (`millimap stress`): one route (one seed) simulated at each of several
// smoke visibilities; the lidar and the radar mapped (the radar reconstructed when a model is
// given, raw otherwise) and both scored against the floor-plan truth over the region each sensor
// observed (mapping/map_evaluation.h), then gated. Writes into the output folder:
//   stress.csv   one line per visibility and sensor
//   stress.json  the scores, the gates' verdicts and the provenance
//   stress.png   F-score at 0.1 m, IoU and Chamfer against visibility
//   v_<visibility>/run, lidar.yaml, radar.yaml (and reconstruction.yaml)  the runs and maps

#include <limits>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "mapping/map_evaluation.h"
#include "mapping/recording_mapper.h"
#include "tools/pipeline/evaluation_gates.h"
#include "tools/pipeline/map_reconstructor.h"
#include "tools/pipeline/scenario_runs.h"

namespace millimap::pipeline {

// Which maps the gates judge.
enum class GatedMaps { kRadar, kLidar, kBoth };  // kRadar: the raw radar grid or its reconstruction

struct StressOptions {
  Scenario scenario;  // its visibility_m is replaced by each of `visibilities_m`
  std::vector<double> visibilities_m{
      std::numeric_limits<double>::infinity(), 20, 10, 5, 2, 1, 0.5};  // inf: clear air
  std::string out;                                                     // output folder
  mapping::PoseSource poses = mapping::PoseSource::kTruth;  // the maps are built with these
  std::string model;             // reconstruction model folder; empty: score the raw radar grid
  MapReconstructor reconstruct;  // runs `model`; needed when it is given
  GatedMaps gated = GatedMaps::kRadar;
  EvaluationGates gates;
};

struct StressRow {
  double visibility_m = 0;
  std::string sensor;  // "lidar", "radar" or "reconstruction"
  mapping::MapEvaluation evaluation;
  bool gated = false;
  std::string failures;  // the gates' EvaluationGates::Failures; "" when they hold
};

struct StressResult {
  std::vector<StressRow> rows;  // lidar then radar, per visibility in the given order
  std::string failures;         // " [sensor at V m] ..." per failed row; "" when all pass
  double wall_s = 0;
  bool Passed() const { return failures.empty(); }
};

// Runs the stress test and writes its files. InputError for an empty visibility list, an empty
// output folder, or a model without a reconstructor.
StressResult RunStressTest(const StressOptions& options);

// stress.csv's text: a header, then one line per row.
std::string StressCsv(const std::vector<StressRow>& rows);

// stress.png's three panels against visibility (clear air on the left, thickest smoke right).
cv::Mat StressPlot(const std::vector<double>& visibilities_m, const std::vector<StressRow>& rows);

}  // namespace millimap::pipeline
