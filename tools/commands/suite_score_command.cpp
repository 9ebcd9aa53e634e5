// `millimap suite score --suite DIR --maps MAPS_DIR [--sensor radar|lidar] [--json]
//   [--min-fscore V] [--min-iou V] [--max-chamfer M]`: a user's maps of a suite's runs
// (MAPS_DIR/<run id>.yaml, one per run, any resolution: resampled onto the truth's grid and
// said so) scored as `evaluate --run` scores, over the observed region the suite froze for the
// sensor the maps were made from, beside the golden figures of our raw radar and lidar maps of
// the same runs. Exit 1 when a gate fails for any run, 2 on bad input (a missing map, a suite of
// another version).

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>

#include "mapping/map_evaluation.h"
#include "sim/core/error.h"
#include "sim/core/image_io.h"
#include "sim/core/json.h"
#include "sim/core/log.h"
#include "sim/core/number_text.h"
#include "sim/core/ros_map_io.h"
#include "tools/cli/command_line.h"
#include "tools/commands/commands.h"
#include "tools/commands/evaluation_gates.h"
#include "tools/commands/provenance.h"
#include "tools/commands/scenario_runs.h"
#include "tools/commands/suite_manifest.h"

namespace millimap::tools {
namespace {

struct ScoreFlags {
  std::string suite, maps, sensor = "radar";
  bool json = false;
  EvaluationGates gates;
};

double GoldenFScore(const SuiteRun& run, const std::string& sensor, double tau) {
  const auto it = run.golden.find(sensor);
  if (it == run.golden.end()) return std::numeric_limits<double>::quiet_NaN();
  for (const Json& f : it->second.at("fscore")) {
    if (std::abs(f.at("tau_m").get<double>() - tau) < 1e-9) return f.at("fscore").get<double>();
  }
  return std::numeric_limits<double>::quiet_NaN();
}

int RunScore(const ScoreFlags& f) {
  const SuiteManifest manifest = ReadSuiteManifest(f.suite);
  // Every map must be there before any is scored.
  for (const SuiteRun& run : manifest.runs) {
    const std::string map = f.maps + "/" + run.id + ".yaml";
    RequireInput(std::filesystem::is_regular_file(map), map,
                 "missing: --maps needs one map per suite run (<run id>.yaml; the ids are in " +
                     f.suite + "/suite.json)");
  }
  mapping::EvaluationOptions options;
  options.taus_m = manifest.taus_m;
  const double gate_tau = manifest.taus_m.front();
  Json results = Json::array();
  std::string failures;
  if (!f.json) {
    std::printf("%-22s %9s %9s %9s %9s %10s %12s %12s\n", "run", "coverage", "P", "R",
                ("F@" + FormatNumber(gate_tau)).c_str(), "Chamfer m", "golden radar",
                "golden lidar");
  }
  for (const SuiteRun& run : manifest.runs) {
    const SuiteScene& scene = manifest.Scene(run.scene);
    const auto region_it = run.regions.find(f.sensor);
    RequireInput(region_it != run.regions.end(), f.suite + "/suite.json",
                 "run '" + run.id + "' has no observed region for the " + f.sensor);
    const RosMap truth = LoadRosMap(f.suite + "/" + scene.truth);
    const mapping::ObservedRegion region = mapping::RegionFromMap(
        LoadRosMap(f.suite + "/" + region_it->second.file), region_it->second.all_surface);
    const std::string map_path = f.maps + "/" + run.id + ".yaml";
    mapping::MapEvaluation e;
    try {
      e = mapping::EvaluateMap(LoadRosMap(map_path), truth, region, options);
    } catch (const InputError& error) {
      ThrowInputError(map_path, error.what());
    }
    if (e.resampled) {
      MM_LOG_WARN("{}: resolution {} m resampled onto the truth's {} m grid", map_path,
                  e.map_resolution_m, e.truth_resolution_m);
    }
    const std::string fail = f.gates.Failures(e, gate_tau);
    if (!fail.empty()) failures += " [" + run.id + "]" + fail;
    Json entry = {{"run", run.id}, {"map", map_path}};
    entry.update(mapping::EvaluationJson(e));
    entry["golden"] = run.golden;
    entry["pass"] = fail.empty();
    results.push_back(entry);
    if (!f.json) {
      const mapping::SurfaceFScore& s = e.surfaces.fscores.front();
      std::printf("%-22s %9.4f %9.4f %9.4f %9.4f %10.4f %12.4f %12.4f%s\n", run.id.c_str(),
                  e.coverage, s.precision, s.recall, s.fscore, e.surfaces.chamfer_m,
                  GoldenFScore(run, "radar", gate_tau), GoldenFScore(run, "lidar", gate_tau),
                  e.resampled ? "  (resampled)" : "");
    }
  }
  if (f.json) {
    Provenance provenance;
    provenance.settings = "suite score sensor=" + f.sensor + " suite=" +
                          manifest.provenance.value("config_hash", std::string());
    for (const SuiteRun& r : manifest.runs) provenance.seeds.push_back(r.seed);
    const Json json = {{"suite", f.suite},
                       {"suite_version", manifest.suite_version},
                       {"suite_provenance", manifest.provenance},
                       {"sensor", f.sensor},
                       {"runs", results},
                       {"pass", failures.empty()},
                       {"provenance", provenance.ToJson()}};
    std::printf("%s\n", JsonLine(json).c_str());
  }
  if (failures.empty()) return 0;
  std::fprintf(stderr, "millimap suite score: gate failed:%s\n", failures.c_str());
  return 1;
}

}  // namespace

void AddSuiteScoreCommand(CLI::App& app, CommandContext& context) {
  CLI::App* suite = CommandGroup(app, "suite", "A frozen evaluation suite: export, score");
  CLI::App* cmd = suite->add_subcommand(
      "score", "Score a mapper's maps of a suite's runs beside our golden radar and lidar figures");
  auto f = std::make_shared<ScoreFlags>();
  cmd->add_option("--suite", f->suite, "Suite folder (suite export --out)")->required();
  cmd->add_option("--maps", f->maps, "Folder with one map per run: <run id>.yaml")->required();
  cmd->add_option("--sensor", f->sensor,
                  "Sensor the maps were made from: the observed region they are scored over")
      ->check(CLI::IsMember({"radar", "lidar"}))
      ->capture_default_str();
  cmd->add_flag("--json", f->json, "Print one JSON object");
  AddEvaluationGateFlags(*cmd, f->gates);
  cmd->callback([f, &context] { context.exit_code = RunScore(*f); });
}

}  // namespace millimap::tools
