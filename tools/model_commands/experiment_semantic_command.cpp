// `millimap experiment semantic --out DIR [--quick] [--seed 1] [--threads N]`: milliMap's
// surface-classification table in our setting, as CSV and Markdown
// (tools/experiments/semantic_experiment.h).

#include <cstdio>
#include <memory>
#include <string>
#include <thread>

#include "tools/cli/threads_flag.h"
#include "tools/experiments/semantic_experiment.h"
#include "tools/model_commands/model_commands.h"

namespace millimap::tools {

void AddExperimentSemanticCommand(CLI::App& app, CommandContext& context) {
  CLI::App* experiment = CommandGroup(app, "experiment", "Experiments of the paper, end to end");
  CLI::App* cmd = experiment->add_subcommand(
      "semantic",
      "Surface classification: every classifier cross-floor and cross-building, confusion, "
      "SOI-width sweep 1..9, out-of-set detection");
  auto options = std::make_shared<experiments::SemanticExperimentOptions>();
  options->threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  cmd->add_option("--out", options->out, "Output folder (scenes, runs, models, tables)")
      ->required();
  cmd->add_flag("--quick", options->quick, "Small buildings and surveys, quick grids (CI)");
  cmd->add_option("--construction-variants", options->construction_variants,
                  "Variants drawn of each construction per building (0: the library's fixed "
                  "constructions; default 4, --quick 3)");
  cmd->add_option("--training-buildings", options->training_buildings,
                  "Office buildings whose floors 0-2 train (seeds seed, seed + 20, ...) and whose "
                  "floor 3 is the cross-floor test (default 3, --quick 1)");
  cmd->add_option("--seed", options->seed, "Seed of the buildings, surveys and training")
      ->capture_default_str();
  AddThreadsFlag(cmd, &options->threads, "Profiles simulated at once (same output)");
  cmd->callback([options, &context] {
    experiments::RunSemanticExperiment(*options);
    std::printf(
        "%s/table.md written (table.csv, width_sweep.csv, confusion_*.csv, "
        "summary.json beside it)\n",
        options->out.c_str());
    context.exit_code = 0;
  });
}

}  // namespace millimap::tools
