// `millimap suite score --suite DIR --maps MAPS_DIR [--sensor radar|lidar] [--json]
//   [--min-fscore V] [--min-iou V] [--max-chamfer M]`: a user's maps of a suite's runs scored
// (tools/pipeline/suite_score.h), printed as a table beside the golden figures or as one JSON
// object. Exit 1 when a gate fails for any run, 2 on bad input (a missing map, a suite of another
// version).

#include <cstdio>
#include <memory>
#include <string>

#include "sim/core/json.h"
#include "sim/core/number_text.h"
#include "tools/cli/command_line.h"
#include "tools/commands/commands.h"
#include "tools/commands/shared_flags.h"
#include "tools/pipeline/suite_score.h"

namespace millimap::tools {
namespace {

struct ScoreFlags {
  pipeline::SuiteScoreOptions options;
  bool json = false;
};

void PrintTable(const pipeline::SuiteScoreResult& result) {
  std::printf("%-22s %9s %9s %9s %9s %10s %12s %12s\n", "run", "coverage", "P", "R",
              ("F@" + FormatNumber(result.gate_tau_m)).c_str(), "Chamfer m", "golden radar",
              "golden lidar");
  for (const pipeline::SuiteRunScore& score : result.runs) {
    const mapping::MapEvaluation& e = score.evaluation;
    const mapping::SurfaceFScore& s = e.surfaces.fscores.front();
    std::printf("%-22s %9.4f %9.4f %9.4f %9.4f %10.4f %12.4f %12.4f%s\n", score.run.c_str(),
                e.coverage, s.precision, s.recall, s.fscore, e.surfaces.chamfer_m,
                score.golden_radar_fscore, score.golden_lidar_fscore,
                e.resampled ? "  (resampled)" : "");
  }
}

int RunScore(const ScoreFlags& f) {
  const pipeline::SuiteScoreResult result = pipeline::ScoreSuite(f.options);
  if (f.json) {
    std::printf("%s\n", JsonLine(pipeline::SuiteScoreJson(f.options, result)).c_str());
  } else {
    PrintTable(result);
  }
  if (result.Passed()) return 0;
  std::fprintf(stderr, "millimap suite score: gate failed:%s\n", result.failures.c_str());
  return 1;
}

}  // namespace

void AddSuiteScoreCommand(CLI::App& app, CommandContext& context) {
  CLI::App* suite = CommandGroup(app, "suite", "A frozen evaluation suite: export, score");
  CLI::App* cmd = suite->add_subcommand(
      "score", "Score a mapper's maps of a suite's runs beside our golden radar and lidar figures");
  auto f = std::make_shared<ScoreFlags>();
  cmd->add_option("--suite", f->options.suite, "Suite folder (suite export --out)")->required();
  cmd->add_option("--maps", f->options.maps, "Folder with one map per run: <run id>.yaml")
      ->required();
  cmd->add_option("--sensor", f->options.sensor,
                  "Sensor the maps were made from: the observed region they are scored over")
      ->check(CLI::IsMember({"radar", "lidar"}))
      ->capture_default_str();
  cmd->add_flag("--json", f->json, "Print one JSON object");
  AddEvaluationGateFlags(cmd, &f->options.gates);
  cmd->callback([f, &context] { context.exit_code = RunScore(*f); });
}

}  // namespace millimap::tools
