// `millimap experiment reconstruction --out DIR [--quick] [--minutes M] [--work DIR]
//   [--threads N] [--seed S] [--pairs P] [--floor-duration S] [--real-duration S]
//   [--no-real-plans]`: milliMap's reconstruction tables in our setting
// (tools/experiments/reconstruction_experiment.h). The work folder (default DIR/work)
// keeps buildings, runs, datasets and models, so a rerun skips what is done.

#include <memory>
#include <string>

#include "sim/core/error.h"
#include "tools/cli/command_line.h"
#include "tools/cli/number_checks.h"
#include "tools/cli/threads_flag.h"
#include "tools/experiments/reconstruction_experiment.h"
#include "tools/model_commands/model_commands.h"

namespace millimap::tools {

void AddExperimentReconstructionCommand(CLI::App& app, CommandContext& /*context*/) {
  struct Flags {
    std::string out, work;
    bool quick = false, no_real_plans = false;
    double minutes = -1, floor_duration = -1, real_duration = -1;
    int threads = 2, office_floors = 0;
    int64_t seed = 1, pairs = 0;
  };
  auto flags = std::make_shared<Flags>();
  CLI::App* group =
      CommandGroup(app, "experiment", "Reproduce the paper's experiments in our setting");
  CLI::App* cmd = group->add_subcommand(
      "reconstruction", "The paper's reconstruction tables in our setting (CSV and Markdown)");
  cmd->add_option("--out", flags->out, "Folder of the tables")->required();
  cmd->add_option("--work", flags->work, "Work folder (default: OUT/work)");
  cmd->add_flag("--quick", flags->quick, "A tiny run for CI (2 floors, seconds of data, 2 steps)");
  cmd->add_option("--minutes", flags->minutes, "Training budget of every network row (10)")
      ->check(Above(0));
  cmd->add_option("--office-floors", flags->office_floors, "Floors of building A (4)")
      ->check(AtLeast(2));
  cmd->add_option("--pairs", flags->pairs, "Training pairs (12000)")->check(AtLeast(1));
  cmd->add_option("--floor-duration", flags->floor_duration,
                  "Simulated s per generated floor (0: the whole route)")
      ->check(AtLeast(0));
  cmd->add_option("--real-duration", flags->real_duration, "Simulated s per real plan (240)")
      ->check(AtLeast(0));
  cmd->add_flag("--no-real-plans", flags->no_real_plans, "Leave out the two real floor plans");
  AddThreadsFlag(cmd, &flags->threads, "Threads");
  cmd->add_option("--seed", flags->seed, "Seed of buildings, runs and training (1)")
      ->check(AtLeast(0));
  cmd->callback([flags] {
    const std::string work = flags->work.empty() ? flags->out + "/work" : flags->work;
    experiments::ExperimentPlan plan =
        flags->quick ? experiments::QuickPlan(work, flags->out) : experiments::ExperimentPlan{};
    plan.work = work;
    plan.out = flags->out;
    plan.threads = flags->threads;
    plan.seed = static_cast<uint64_t>(flags->seed);
    if (flags->minutes > 0) plan.minutes = flags->minutes;
    if (flags->office_floors > 0) plan.office_floors = flags->office_floors;
    if (flags->pairs > 0) plan.target_pairs = static_cast<size_t>(flags->pairs);
    if (flags->floor_duration >= 0) plan.floor_duration_s = flags->floor_duration;
    if (flags->real_duration >= 0) plan.real_duration_s = flags->real_duration;
    if (flags->no_real_plans) plan.real_plans = false;
    experiments::RunReconstructionExperiment(plan);
  });
}

}  // namespace millimap::tools
