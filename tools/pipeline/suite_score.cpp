#include "tools/pipeline/suite_score.h"

#include <cmath>
#include <filesystem>
#include <limits>

#include "sim/core/error.h"
#include "sim/core/log.h"
#include "sim/core/ros_map_io.h"
#include "tools/pipeline/provenance.h"

namespace millimap::pipeline {
namespace {

double GoldenFScore(const SuiteRun& run, const std::string& sensor, double tau) {
  const auto it = run.golden.find(sensor);
  if (it == run.golden.end()) return std::numeric_limits<double>::quiet_NaN();
  for (const Json& f : it->second.at("fscore")) {
    if (std::abs(f.at("tau_m").get<double>() - tau) < 1e-9) return f.at("fscore").get<double>();
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

SuiteScoreResult ScoreSuite(const SuiteScoreOptions& o) {
  SuiteScoreResult result;
  result.manifest = ReadSuiteManifest(o.suite);
  const SuiteManifest& manifest = result.manifest;
  // Every map must be there before any is scored.
  for (const SuiteRun& run : manifest.runs) {
    const std::string map = o.maps + "/" + run.id + ".yaml";
    RequireInput(std::filesystem::is_regular_file(map), map,
                 "missing: --maps needs one map per suite run (<run id>.yaml; the ids are in " +
                     o.suite + "/suite.json)");
  }
  mapping::EvaluationOptions options;
  options.taus_m = manifest.taus_m;
  result.gate_tau_m = manifest.taus_m.front();
  for (const SuiteRun& run : manifest.runs) {
    const SuiteScene& scene = manifest.Scene(run.scene);
    const auto region_it = run.regions.find(o.sensor);
    RequireInput(region_it != run.regions.end(), o.suite + "/suite.json",
                 "run '" + run.id + "' has no observed region for the " + o.sensor);
    const RosMap truth = LoadRosMap(o.suite + "/" + scene.truth);
    const mapping::ObservedRegion region = mapping::RegionFromMap(
        LoadRosMap(o.suite + "/" + region_it->second.file), region_it->second.all_surface);
    SuiteRunScore score;
    score.run = run.id;
    score.map = o.maps + "/" + run.id + ".yaml";
    try {
      score.evaluation = mapping::EvaluateMap(LoadRosMap(score.map), truth, region, options);
    } catch (const InputError& error) {
      ThrowInputError(score.map, error.what());
    }
    if (score.evaluation.resampled) {
      MM_LOG_WARN("{}: resolution {} m resampled onto the truth's {} m grid", score.map,
                  score.evaluation.map_resolution_m, score.evaluation.truth_resolution_m);
    }
    score.golden_radar_fscore = GoldenFScore(run, "radar", result.gate_tau_m);
    score.golden_lidar_fscore = GoldenFScore(run, "lidar", result.gate_tau_m);
    score.failures = o.gates.Failures(score.evaluation, result.gate_tau_m);
    if (!score.failures.empty()) result.failures += " [" + run.id + "]" + score.failures;
    result.runs.push_back(std::move(score));
  }
  return result;
}

Json SuiteScoreJson(const SuiteScoreOptions& o, const SuiteScoreResult& result) {
  const SuiteManifest& manifest = result.manifest;
  Json runs = Json::array();
  for (size_t i = 0; i < result.runs.size(); ++i) {
    const SuiteRunScore& score = result.runs[i];
    Json entry = {{"run", score.run}, {"map", score.map}};
    entry.update(mapping::EvaluationJson(score.evaluation));
    entry["golden"] = manifest.runs[i].golden;
    entry["pass"] = score.failures.empty();
    runs.push_back(entry);
  }
  Provenance provenance;
  provenance.settings = "suite score sensor=" + o.sensor +
                        " suite=" + manifest.provenance.value("config_hash", std::string());
  for (const SuiteRun& r : manifest.runs) provenance.seeds.push_back(r.seed);
  return {{"suite", o.suite},
          {"suite_version", manifest.suite_version},
          {"suite_provenance", manifest.provenance},
          {"sensor", o.sensor},
          {"runs", runs},
          {"pass", result.Passed()},
          {"provenance", provenance.ToJson()}};
}

}  // namespace millimap::pipeline
