// `millimap bench upsample [--model DIR] [--frames N] [--json]`: inference speed of an
// upsampler, one frame at a time on one core, as `millimap upsample` runs it, on seeded random
// radar images (tools/experiments/model_benchmarks.h). Reports the median and the mean
// milliseconds per frame after a warm-up.

#include <cstdio>
#include <memory>
#include <string>

#include "sim/core/json.h"
#include "tools/cli/command_line.h"
#include "tools/cli/number_checks.h"
#include "tools/experiments/model_benchmarks.h"
#include "tools/model_commands/model_commands.h"

namespace millimap::tools {

void AddBenchUpsampleCommand(CLI::App& app, CommandContext& /*context*/) {
  struct Flags {
    experiments::UpsampleBenchmarkOptions options;
    bool json = false;
  };
  auto flags = std::make_shared<Flags>();
  flags->options.model = DefaultUpsamplerDir();
  CLI::App* bench = CommandGroup(
      app, "bench", "Benchmarks: the speed of the simulators, the mapping and the dataset");
  CLI::App* cmd = bench->add_subcommand("upsample", "Upsampler inference ms per frame on one core");
  cmd->add_option("--model", flags->options.model,
                  "Model directory (default: the shipped one, models/pretrained/upsampler)");
  cmd->add_option("--frames", flags->options.frames, "Frames timed (default 50)")
      ->check(AtLeast(1));
  cmd->add_flag("--json", flags->json, "Print one JSON line");
  cmd->callback([flags] {
    const experiments::UpsampleBenchmark r = experiments::RunUpsampleBenchmark(flags->options);
    if (flags->json) {
      std::printf("%s\n",
                  JsonLine(Json{{"frames", flags->options.frames},
                                {"history", r.history},
                                {"ms_per_frame_median_1_thread", r.ms_per_frame_median_1_thread},
                                {"ms_per_frame_mean_1_thread", r.ms_per_frame_mean_1_thread}})
                      .c_str());
    } else {
      std::printf("%-40s %10.2f ms (mean %.2f)\n", "per frame, 1 core, median",
                  r.ms_per_frame_median_1_thread, r.ms_per_frame_mean_1_thread);
    }
  });
}

}  // namespace millimap::tools
