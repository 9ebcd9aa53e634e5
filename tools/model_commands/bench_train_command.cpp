// `millimap bench train [--config FILE] [--pairs N] [--steps N] [--json]`: the speed of one
// reconstruction training step (tools/experiments/model_benchmarks.h): the config's networks and
// losses on seeded random pairs in memory, after warm-up steps, on one intra-op thread and on
// two. Reports steps a second and the milliseconds a step in each stage:
//   batch                 the batch's tensors from the pairs in memory
//   generator             the generator's forward pass
//   gan                   the discriminator on the real and generated maps, GAN and FM losses
//   perceptual            the feature network on both maps
//   prior                 the map prior and L1 terms
//   generator update      the generator loss's backward pass and Adam step
//   discriminator update  the discriminator's own forward, backward and Adam step

#include <cstdio>
#include <memory>
#include <string>

#include "sim/core/json.h"
#include "tools/cli/command_line.h"
#include "tools/cli/number_checks.h"
#include "tools/config/config_paths.h"
#include "tools/experiments/model_benchmarks.h"
#include "tools/model_commands/model_commands.h"

namespace millimap::tools {
namespace {

struct BenchTrainFlags {
  experiments::TrainBenchmarkOptions options;
  bool json = false;
};

Json StagesJson(const experiments::TrainStageMs& ms) {
  return {{"batch_ms", ms.batch},
          {"generator_ms", ms.generator},
          {"gan_ms", ms.gan},
          {"perceptual_ms", ms.perceptual},
          {"prior_ms", ms.prior},
          {"generator_update_ms", ms.generator_update},
          {"discriminator_update_ms", ms.discriminator_update},
          {"total_ms", ms.total}};
}

void PrintReport(const BenchTrainFlags& f, const experiments::TrainBenchmark& r) {
  if (f.json) {
    const Json json = {{"batch", r.batch},
                       {"steps", f.options.steps},
                       {"one_thread", StagesJson(r.one_thread)},
                       {"two_threads", StagesJson(r.two_threads)},
                       {"steps_per_s_1_thread", r.steps_per_s_1_thread},
                       {"steps_per_s_2_threads", r.steps_per_s_2_threads}};
    std::printf("%s\n", JsonLine(json).c_str());
    return;
  }
  const auto& a = r.one_thread;
  const auto& b = r.two_threads;
  std::printf("%-30s %10s %10s\n", ("ms a step, batch " + std::to_string(r.batch)).c_str(),
              "1 core", "2 cores");
  const auto row = [](const char* name, double one, double two) {
    std::printf("%-30s %10.1f %10.1f\n", name, one, two);
  };
  row("batch", a.batch, b.batch);
  row("generator", a.generator, b.generator);
  row("gan (D on real, fake)", a.gan, b.gan);
  row("perceptual", a.perceptual, b.perceptual);
  row("prior, L1", a.prior, b.prior);
  row("generator update", a.generator_update, b.generator_update);
  row("discriminator update", a.discriminator_update, b.discriminator_update);
  row("total", a.total, b.total);
  std::printf("%-30s %10.2f %10.2f\n", "steps a second", r.steps_per_s_1_thread,
              r.steps_per_s_2_threads);
}

}  // namespace

void AddBenchTrainCommand(CLI::App& app, CommandContext& /*context*/) {
  auto flags = std::make_shared<BenchTrainFlags>();
  flags->options.config = config::BundledConfig("train/default.yaml");
  CLI::App* bench = CommandGroup(
      app, "bench", "Benchmarks: the speed of the simulators, the mapping and the dataset");
  CLI::App* cmd =
      bench->add_subcommand("train", "Training ms a step by stage, steps a second (1, 2 cores)");
  cmd->add_option("--config", flags->options.config,
                  "Training config (default: configs/train/default.yaml)");
  cmd->add_option("--pairs", flags->options.pairs,
                  "Random pairs in memory the batches are drawn from (default 256)")
      ->check(AtLeast(1));
  cmd->add_option("--warmup", flags->options.warmup, "Steps run before each timing (default 2)")
      ->check(AtLeast(0));
  cmd->add_option("--steps", flags->options.steps, "Steps timed on each core count (default 10)")
      ->check(AtLeast(1));
  cmd->add_flag("--json", flags->json, "Print one JSON line");
  cmd->callback([flags] { PrintReport(*flags, experiments::RunTrainBenchmark(flags->options)); });
}

}  // namespace millimap::tools
