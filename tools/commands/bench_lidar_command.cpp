// `millimap bench lidar`: full lidar scans per second on one core, in clear air and in smoke,
// in the benchmark office room (sim/lidar/lidar_bench.h).

#include <cstdio>
#include <string>

#include "sim/core/error.h"
#include "sim/core/json.h"
#include "sim/lidar/lidar_bench.h"
#include "tools/commands/commands.h"
#include "tools/commands/shared_flags.h"
#include "tools/config/config_paths.h"
#include "tools/config/lidar_config.h"
#include "tools/config/smoke_config.h"

namespace millimap::tools {

void AddBenchLidarCommand(CLI::App& app, CommandContext& context) {
  CLI::App* bench = CommandGroup(
      app, "bench", "Benchmarks: the speed of the simulators, the mapping and the dataset");
  CLI::App* cmd = bench->add_subcommand(
      "lidar",
      "Time full lidar scans (16 x 1800 beams for the VLP-16) on one core, clear and in smoke");
  struct Flags {
    std::string lidar = config::BundledConfig("lidar/vlp16.yaml");
    std::string smoke = "visibility=10";
    int scans = 40;
    uint64_t seed = 1;
    bool json = false;
  };
  auto flags = std::make_shared<Flags>();
  AddLidarConfigFlag(cmd, &flags->lidar);
  cmd->add_option("--smoke", flags->smoke,
                  "Smoke for the smoke timing: a smoke YAML, or visibility=<m> / soot=<g/m^3>")
      ->capture_default_str();
  cmd->add_option("--scans", flags->scans, "Scans timed per condition")->capture_default_str();
  cmd->add_option("--seed", flags->seed, "Range-noise seed")->capture_default_str();
  cmd->add_flag("--json", flags->json, "Print the figures as JSON");
  cmd->callback([flags, &context] {
    LidarBenchOptions options;
    options.lidar = config::LoadLidarConfig(flags->lidar);
    options.smoke = config::LoadSmokeSpecOrConfig(flags->smoke);
    if (flags->scans < 1) ThrowInputError("--scans", "expected at least 1 scan");
    options.scans = flags->scans;
    options.seed = flags->seed;
    const LidarBenchResult r = BenchLidar(options);
    if (flags->json) {
      const Json json = {{"scans_per_s_one_core_clear", r.scans_per_s_one_core_clear},
                         {"scans_per_s_one_core_smoke", r.scans_per_s_one_core_smoke},
                         {"wall_scans_per_s_clear", r.wall_scans_per_s_clear},
                         {"wall_scans_per_s_smoke", r.wall_scans_per_s_smoke},
                         {"beams_per_scan", r.beams_per_scan},
                         {"points_per_scan_clear", r.returns_per_scan_clear},
                         {"smoke_returns_per_scan", r.smoke_returns_per_scan_smoke},
                         {"dropouts_per_scan_smoke", r.dropouts_per_scan_smoke}};
      std::printf("%s\n", JsonLine(json).c_str());
    } else {
      std::printf("%s\n", r.ToString().c_str());
    }
    context.exit_code = 0;
  });
}

}  // namespace millimap::tools
