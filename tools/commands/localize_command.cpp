// `millimap localize --map M.yaml --run RUN [--trials 50] [--seed K] [--frames 300]
//   [--frames-per-scan 1] [--odom-alpha 0.02] --out DIR [--json] [--threads N]`: amcl on the
// radar over many trials (tools/pipeline/localization_study.h), its files written into DIR;
// prints the means and medians. Exit 2 on bad input (a run without radar frames, true or
// odometry poses).

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>

#include "tools/cli/number_checks.h"
#include "tools/commands/commands.h"
#include "tools/commands/shared_flags.h"
#include "tools/pipeline/localization_study.h"

namespace millimap::tools {
namespace {

struct LocalizeFlags {
  pipeline::LocalizationStudyOptions study;
  bool json = false;
};

void RunLocalize(const LocalizeFlags& flags) {
  const pipeline::LocalizationStudyOptions& f = flags.study;
  const pipeline::LocalizationStudy study = pipeline::RunLocalizationStudy(f);
  const mapping::LocalizationReport& report = study.report;
  if (flags.json) {
    std::printf("%s\n", JsonLine(study.json).c_str());
  } else {
    std::printf("%-28s %8.4f m (median %.4f m)\n", "translation error, mean",
                report.mean_translation_m, report.median_translation_m);
    std::printf("%-28s %8.4f rad (median %.4f rad)\n", "orientation error, mean",
                report.mean_orientation_rad, report.median_orientation_rad);
    std::printf("%-28s %8zu, %d frames each; wrote %s/localization_cdf.png\n", "trials",
                report.trials.size(), f.trials.frames, f.out.c_str());
  }
}

}  // namespace

void AddLocalizeCommand(CLI::App& app, CommandContext& /*context*/) {
  CLI::App* cmd = app.add_subcommand(
      "localize", "Monte Carlo localisation (amcl) on a map from a run's radar: error CDFs");
  auto f = std::make_shared<LocalizeFlags>();
  f->study.trials.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  cmd->add_option("--map", f->study.map, "Map to localise on (map_server YAML)")->required();
  cmd->add_option("--run", f->study.run, "Recording with radar frames, true and odometry poses")
      ->required();
  cmd->add_option("--out", f->study.out, "Folder for localization.csv, .json and _cdf.png")
      ->required();
  cmd->add_option("--trials", f->study.trials.trials,
                  "Trials, each from a random start on the route")
      ->check(Above(0))
      ->capture_default_str();
  cmd->add_option("--seed", f->study.trials.seed, "Seed of the trials' draws")
      ->capture_default_str();
  cmd->add_option("--frames", f->study.trials.frames,
                  "Radar frames each trial runs; the error is taken at its last")
      ->check(Above(0))
      ->capture_default_str();
  cmd->add_option("--frames-per-scan", f->study.trials.frames_per_scan,
                  "Radar frames merged (through the odometry) into each scan")
      ->check(Above(0))
      ->capture_default_str();
  cmd->add_option_function<double>(
         "--odom-alpha",
         [f](double a) {
           f->study.trials.amcl.motion = {a, a, a, a};
         },
         "amcl's odom_alpha1..4, all four (default 0.02, calibrated to the simulated robot's "
         "odometry; amcl's own default is 0.2)")
      ->check(AtLeast(0));
  cmd->add_flag("--json", f->json, "Print one JSON object");
  AddThreadsFlag(cmd, &f->study.trials.threads, "Trials run at once (same result)");
  AddAllowIncompleteFlag(cmd, &f->study.allow_incomplete);
  cmd->callback([f] { RunLocalize(*f); });
}

}  // namespace millimap::tools
