// `millimap radar import-cfg X.cfg [--out radar.yaml]`: reads a TI mmWave SDK .cfg and prints
// (or writes, atomically) the equivalent millimap radar YAML, followed on stderr by the derived
// figures.

#include <cstdio>
#include <string>

#include "sim/core/atomic_file.h"
#include "sim/core/log.h"
#include "sim/radar/config/ti_cfg_import.h"
#include "tools/commands/commands.h"
#include "tools/config/radar_config_loader.h"

namespace millimap::tools {

void AddRadarImportCfgCommand(CLI::App& app, CommandContext& /*context*/) {
  CLI::App* radar = CommandGroup(app, "radar", "Radar model: configurations and signal chain");
  CLI::App* cmd = radar->add_subcommand(
      "import-cfg", "Convert a TI mmWave .cfg (profileCfg, frameCfg, cfarCfg, ...) to radar YAML");
  auto cfg_path = std::make_shared<std::string>();
  auto out_path = std::make_shared<std::string>();
  cmd->add_option("cfg", *cfg_path, "TI .cfg file")->required();
  cmd->add_option("--out", *out_path, "Write the YAML here instead of printing it");
  cmd->callback([cfg_path, out_path] {
    const TiCfgImport imported = ImportTiCfgFile(*cfg_path);
    for (const std::string& ignored : imported.ignored_commands) {
      MM_LOG_DEBUG("{}: ignored {}", *cfg_path, ignored);
    }
    const std::string yaml = config::RadarConfigToYaml(imported.config);
    if (out_path->empty()) {
      std::fputs(yaml.c_str(), stdout);
    } else {
      WriteFileAtomic(*out_path, yaml);
      MM_LOG_INFO("wrote {}", *out_path);
    }
    const RadarConfig& c = imported.config;
    const TiVisualizerFigures ti = ComputeTiVisualizerFigures(c);
    MM_LOG_INFO(
        "range resolution {:.4f} m (TI visualizer {:.3f} m), bin {:.4f} m, max range {:.2f} m "
        "(TI visualizer {:.2f} m), max velocity {:.2f} m/s, velocity resolution {:.2f} m/s",
        c.RangeResolution(), ti.range_resolution_m, c.RangeBinSize(), c.MaxRange(), ti.max_range_m,
        c.MaxVelocity(), ti.velocity_resolution_mps);
  });
}

}  // namespace millimap::tools
