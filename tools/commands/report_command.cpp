// `millimap report --out DIR [--run RUN ...] [--real RUN ...] [--stress DIR ...]
//   [--localize DIR ...] [--semantic PNG ...] [--experiment DIR ...] [--upsampling DIR ...]
//   [--model MODEL_DIR] [--poses truth|odom] [--title TEXT]`: the HTML page of
// tools/pipeline/report_page.h, the runs reconstructed by `millimap reconstruct` with --model.

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>

#include "tools/commands/commands.h"
#include "tools/commands/reconstruct_child.h"
#include "tools/commands/shared_flags.h"
#include "tools/pipeline/report_page.h"

namespace millimap::tools {

void AddReportCommand(CLI::App& app, CommandContext& /*context*/) {
  CLI::App* cmd = app.add_subcommand(
      "report",
      "One HTML page of maps, scores, curves and tables, gathered from runs and the "
      "other commands' outputs");
  auto f = std::make_shared<pipeline::ReportOptions>();
  f->threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  f->reconstruct = ReconstructInChild;
  cmd->add_option("--out", f->out, "Folder of index.html and its figures")->required();
  cmd->add_option("--run", f->runs,
                  "Simulated Recording: truth, lidar, raw radar and reconstruction side by "
                  "side, scored (repeatable)");
  cmd->add_option("--real", f->real,
                  "Real Recording (imported): raw radar map, reconstruction, and its radar "
                  "statistics against the first --run's (repeatable)");
  cmd->add_option("--stress", f->stress, "Output folder of `millimap stress` (repeatable)");
  cmd->add_option("--localize", f->localize, "Output folder of `millimap localize` (repeatable)");
  cmd->add_option("--semantic", f->semantic,
                  "Picture written by `millimap classify map` (repeatable)");
  cmd->add_option("--upsampling", f->upsampling,
                  "Folder of `millimap evaluate --polar ... --out DIR` (repeatable)");
  cmd->add_option("--experiment", f->experiments,
                  "Output folder of `millimap experiment ...` with its table.csv (repeatable)");
  cmd->add_option("--model", f->model,
                  "Reconstruction model folder: reconstruct each run's radar with it");
  cmd->add_option("--poses", f->poses, "Poses the simulated runs are mapped with")
      ->check(CLI::IsMember({"truth", "odom"}))
      ->capture_default_str();
  cmd->add_option("--title", f->title, "Title of the page")->capture_default_str();
  AddThreadsFlag(cmd, &f->threads, "Threads casting the observed regions (same result)");
  cmd->callback([f] {
    pipeline::WriteReport(*f);
    std::printf("Report: %s/index.html\n", f->out.c_str());
  });
}

}  // namespace millimap::tools
