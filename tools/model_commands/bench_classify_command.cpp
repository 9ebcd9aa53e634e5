// `millimap bench classify [--model MODEL_DIR] [--sois 20000] [--batch 30] [--json]`: the speed
// of a surface classifier on one core, in microseconds per SOI: one SOI at a time (as a robot
// classifies each frame), and a stop's profiles at once (--batch). Default model: the shipped
// CNN (models/pretrained/surface_cnn). The SOIs are drawn from the model's own standardisation
// statistics (tools/experiments/model_benchmarks.h), so no run is needed. milliMap: 0.02 ms a
// frame on a netbook.

#include <cstdio>
#include <memory>
#include <string>

#include "sim/core/json.h"
#include "tools/cli/number_checks.h"
#include "tools/experiments/model_benchmarks.h"
#include "tools/model_commands/model_commands.h"

namespace millimap::tools {
namespace {

struct BenchClassifyFlags {
  experiments::ClassifyBenchmarkOptions options;
  bool json = false;
};

void PrintReport(const BenchClassifyFlags& f, const experiments::ClassifyBenchmark& r) {
  const experiments::ClassifyBenchmarkOptions& o = f.options;
  if (f.json) {
    const Json j = {{"classifier", r.classifier},
                    {"model", o.model},
                    {"soi_width", r.soi_width},
                    {"sois", o.sois},
                    {"threads", 1},
                    {"us_per_soi_single", r.us_per_soi_single},
                    {"batch", o.batch},
                    {"us_per_soi_batched", r.us_per_soi_batched}};
    std::printf("%s\n", JsonLine(j).c_str());
    return;
  }
  std::printf(
      "%s (SOI width %d) on one core: %.2f us per SOI one at a time, %.2f us per SOI "
      "in batches of %d (%d SOIs)\n",
      r.classifier.c_str(), r.soi_width, r.us_per_soi_single, r.us_per_soi_batched, o.batch,
      o.sois);
}

}  // namespace

void AddBenchClassifyCommand(CLI::App& app, CommandContext& context) {
  CLI::App* bench = CommandGroup(app, "bench", "Measure the speed of the simulators");
  CLI::App* cmd = bench->add_subcommand(
      "classify", "Time the surface classifier on one core: microseconds per SOI");
  auto flags = std::make_shared<BenchClassifyFlags>();
  flags->options.model = DefaultSurfaceModelDir();
  cmd->add_option("--model", flags->options.model, "Model folder")->capture_default_str();
  cmd->add_option("--sois", flags->options.sois, "SOIs timed")
      ->check(Between(1, 1e7))
      ->capture_default_str();
  cmd->add_option("--batch", flags->options.batch, "SOIs a call in the batched timing (a stop's)")
      ->check(Between(1, 1e5))
      ->capture_default_str();
  cmd->add_flag("--json", flags->json, "Print the figures as JSON");
  cmd->callback([flags, &context] {
    PrintReport(*flags, experiments::RunClassifyBenchmark(flags->options));
    context.exit_code = 0;
  });
}

}  // namespace millimap::tools
