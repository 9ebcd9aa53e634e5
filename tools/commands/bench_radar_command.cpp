// `millimap bench radar [--frames 60] [--radar awr1443.yaml] [--image on|off] [--json]`: radar
// frames per second on one core in a generated ~1,100 m^2 office, the split by stage and the
// ratio to bare Embree (sim/radar/radar_bench.h).

#include <cstdio>
#include <memory>
#include <string>

#include "sim/core/error.h"
#include "sim/radar/radar_bench.h"
#include "tools/commands/commands.h"
#include "tools/commands/shared_flags.h"
#include "tools/config/config_paths.h"
#include "tools/config/construction_config.h"
#include "tools/config/radar_config_loader.h"

namespace millimap::tools {

void AddBenchRadarCommand(CLI::App& app, CommandContext& context) {
  CLI::App* bench = CommandGroup(
      app, "bench", "Benchmarks: the speed of the simulators, the mapping and the dataset");
  CLI::App* cmd = bench->add_subcommand(
      "radar",
      "Time radar frames (trace + synthesis + FFT/CFAR) on one core in a generated office");
  struct Flags {
    std::string radar = config::BundledConfig("radar/awr1443.yaml");
    int frames = 60;
    int tiles = 4;
    uint64_t seed = 1;
    std::string image;  // empty: as the radar config says
    bool json = false;
  };
  auto flags = std::make_shared<Flags>();
  AddRadarConfigFlag(cmd, &flags->radar);
  cmd->add_option("--frames", flags->frames, "Frames timed")->capture_default_str();
  cmd->add_option("--tiles", flags->tiles, "Office floors laid side by side (1 to 4)")
      ->capture_default_str();
  cmd->add_option("--seed", flags->seed, "Thermal-noise seed")->capture_default_str();
  cmd->add_option("--image", flags->image,
                  "The range-azimuth image of each frame, on or off (default: as the radar "
                  "config's range_azimuth_image.enabled)")
      ->check(CLI::IsMember({"on", "off"}));
  cmd->add_flag("--json", flags->json, "Print the figures as JSON");
  cmd->callback([flags, &context] {
    RadarBenchOptions options;
    options.radar = config::LoadRadarConfig(flags->radar);
    options.simulator = config::LoadRadarSimulatorOptions(flags->radar);
    if (!flags->image.empty()) options.radar.range_azimuth_image.enabled = flags->image == "on";
    RequireInput(flags->frames >= 1, "--frames", "expected at least 1 frame");
    RequireInput(flags->tiles >= 1 && flags->tiles <= 4, "--tiles", "expected 1 to 4");
    options.frames = flags->frames;
    options.tiles = flags->tiles;
    options.seed = flags->seed;
    const RadarBenchResult r = BenchRadar(options, config::LoadBundledConstructionLibrary());
    std::printf("%s\n", (flags->json ? r.ToJson() : r.ToString()).c_str());
    context.exit_code = 0;
  });
}

}  // namespace millimap::tools
