// `millimap radar compare --sim RUN --real RUN [--max-range M] [--json] [--plot out.png]`: the
// distributions a radar board reports (points per frame, range, |azimuth|, SNR, radial
// velocity) of a simulated and a real Recording side by side, each with its Kolmogorov-Smirnov
// distance (mapping/radar_compare.h), and optionally a figure of the histograms
// (mapping/radar_compare_figure.h), written atomically.

#include <cstdio>
#include <limits>
#include <memory>
#include <string>

#include "mapping/radar_compare.h"
#include "mapping/radar_compare_figure.h"
#include "sim/core/image_io.h"
#include "sim/core/log.h"
#include "sim/recording/recording_reader.h"
#include "tools/cli/number_checks.h"
#include "tools/commands/commands.h"

namespace millimap::tools {

void AddRadarCompareCommand(CLI::App& app, CommandContext& context) {
  CLI::App* radar = CommandGroup(app, "radar", "Radar model: configurations and signal chain");
  CLI::App* cmd = radar->add_subcommand(
      "compare",
      "A simulated and a real run's radar distributions side by side, with KS distances");
  struct Flags {
    std::string sim, real, plot;
    double max_range = std::numeric_limits<double>::infinity();
    bool json = false;
    bool allow_incomplete = false;
  };
  auto flags = std::make_shared<Flags>();
  cmd->add_option("--sim", flags->sim, "Simulated Recording")->required();
  cmd->add_option("--real", flags->real, "Real (imported) Recording")->required();
  cmd->add_option("--max-range", flags->max_range,
                  "Leave out points beyond this range in both runs, m (default: none)")
      ->check(Above(0));
  cmd->add_flag("--json", flags->json, "Print the figures as JSON");
  cmd->add_option("--plot", flags->plot, "Write a figure of the histograms (.png)");
  AddAllowIncompleteFlag(cmd, &flags->allow_incomplete);
  cmd->callback([flags, &context] {
    const IncompleteRuns incomplete = AllowIncomplete(flags->allow_incomplete);
    const RecordingReader sim = RecordingReader::Open(flags->sim, incomplete);
    const RecordingReader real = RecordingReader::Open(flags->real, incomplete);
    mapping::RadarCompareOptions options;
    options.max_range_m = flags->max_range;
    const mapping::RadarComparison comparison = mapping::CompareRadarRuns(sim, real, options);
    if (!flags->plot.empty()) {
      WriteImage(flags->plot, mapping::DrawRadarComparison(comparison));
      MM_LOG_INFO("wrote {}", flags->plot);
    }
    std::printf("%s", flags->json ? (comparison.ToJson() + "\n").c_str()
                                  : comparison.ToString().c_str());
    context.exit_code = 0;
  });
}

}  // namespace millimap::tools
