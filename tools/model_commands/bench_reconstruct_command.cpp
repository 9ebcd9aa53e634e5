// `millimap bench reconstruct [--model DIR] [--patches N] [--json]`: inference speed of a
// reconstruction model on seeded random 64 x 64 patches (tools/experiments/model_benchmarks.h).
// Reports, after one warm-up pass each:
//   ms_per_patch_1_thread   one patch at a time on one core (the paper's per-patch latency);
//   ms_per_patch_batched_1_thread   batches of --batch on one core;
//   patches_per_s_2_threads   batches of --batch on two cores.

#include <cstdio>
#include <memory>
#include <string>

#include "sim/core/json.h"
#include "tools/cli/command_line.h"
#include "tools/cli/number_checks.h"
#include "tools/experiments/model_benchmarks.h"
#include "tools/model_commands/model_commands.h"

namespace millimap::tools {
namespace {

struct BenchReconstructFlags {
  experiments::ReconstructBenchmarkOptions options;
  bool json = false;
};

void PrintReport(const BenchReconstructFlags& f, const experiments::ReconstructBenchmark& r) {
  if (f.json) {
    const Json json = {{"patch_px", r.patch_px},
                       {"patches", f.options.patches},
                       {"batch", f.options.batch},
                       {"ms_per_patch_1_thread", r.ms_per_patch_1_thread},
                       {"ms_per_patch_batched_1_thread", r.ms_per_patch_batched_1_thread},
                       {"patches_per_s_2_threads", r.patches_per_s_2_threads}};
    std::printf("%s\n", JsonLine(json).c_str());
    return;
  }
  std::printf("%-40s %10.2f ms\n", "per patch, one at a time, 1 core", r.ms_per_patch_1_thread);
  std::printf("%-40s %10.2f ms\n",
              ("per patch, batches of " + std::to_string(f.options.batch) + ", 1 core").c_str(),
              r.ms_per_patch_batched_1_thread);
  std::printf("%-40s %10.1f /s\n", "patches per second, batched, 2 cores",
              r.patches_per_s_2_threads);
}

}  // namespace

void AddBenchReconstructCommand(CLI::App& app, CommandContext& /*context*/) {
  auto flags = std::make_shared<BenchReconstructFlags>();
  flags->options.model = DefaultModelDir();
  CLI::App* bench = CommandGroup(
      app, "bench", "Benchmarks: the speed of the simulators, the mapping and the dataset");
  CLI::App* cmd = bench->add_subcommand("reconstruct", "Inference ms per patch (1 and 2 cores)");
  cmd->add_option("--model", flags->options.model,
                  "Model directory (default: the shipped one, models/pretrained/reconstruction)");
  cmd->add_option("--patches", flags->options.patches, "Patches timed (default 64)")
      ->check(AtLeast(1));
  cmd->add_option("--batch", flags->options.batch,
                  "Patches per forward pass when batched (default 16)")
      ->check(AtLeast(1));
  cmd->add_flag("--json", flags->json, "Print one JSON line");
  cmd->callback(
      [flags] { PrintReport(*flags, experiments::RunReconstructBenchmark(flags->options)); });
}

}  // namespace millimap::tools
