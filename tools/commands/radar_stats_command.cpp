// `millimap radar stats --run RUN [--truth MAP.yaml | --no-truth] [--json]`: statistics of a
// Recording's radar stream (mapping/radar_run_stats.h): points per frame, ghost fractions
// (median, p95, p95 at corridor corners, the worst frame and the share over 75 %) and the
// lidar / radar point ratio.
// Corners need the scene's ground truth: --truth, else the run's scene (recording.yaml `scene`,
// found by FindRunScene) rasterised at 0.05 m; without either the corner figure is null.

#include <cstdio>
#include <optional>
#include <string>

#include "mapping/radar_run_stats.h"
#include "sim/core/error.h"
#include "sim/core/log.h"
#include "sim/core/ros_map_io.h"
#include "sim/recording/recording_reader.h"
#include "sim/scene/truth/ground_truth.h"
#include "tools/commands/commands.h"
#include "tools/config/scene_truth.h"

namespace millimap::tools {

void AddRadarStatsCommand(CLI::App& app, CommandContext& context) {
  CLI::App* radar = CommandGroup(app, "radar", "Radar model: configurations and signal chain");
  CLI::App* cmd = radar->add_subcommand("stats",
                                        "Points per frame, ghost fractions (also at corners and "
                                        "the worst frame), lidar/radar point ratio");
  struct Flags {
    std::string run, truth;
    bool no_truth = false;
    bool json = false;
    bool allow_incomplete = false;
  };
  auto flags = std::make_shared<Flags>();
  cmd->add_option("--run", flags->run, "Recording directory")->required();
  cmd->add_option("--truth", flags->truth, "Ground-truth ROS map YAML (default: the run's scene)");
  cmd->add_flag("--no-truth", flags->no_truth, "No ground truth: skip the corner statistic");
  cmd->add_flag("--json", flags->json, "Print the figures as JSON");
  AddAllowIncompleteFlag(cmd, &flags->allow_incomplete);
  cmd->callback([flags, &context] {
    RequireInput(!(flags->no_truth && !flags->truth.empty()), "--no-truth",
                 "cannot be combined with --truth");
    const RecordingReader run =
        RecordingReader::Open(flags->run, AllowIncomplete(flags->allow_incomplete));
    RequireInput(run.header().radar.present && run.num_radar_frames() > 0, flags->run,
                 run.header().profiles.present
                     ? "run has no radar frames, only range profiles (a survey run); radar stats "
                       "needs radar point frames (simulate --mode robot or handheld)"
                     : "run has no radar frames");
    std::optional<RosMap> truth;
    if (!flags->truth.empty()) {
      truth = LoadRosMap(flags->truth);
    } else if (!flags->no_truth) {
      GroundTruthOptions options;
      options.resolution = 0.05;
      truth = config::RasteriseRunScene(run, options);
      if (!truth) MM_LOG_WARN("no corner statistic without the scene's truth");
    }
    const mapping::RadarRunStats stats =
        mapping::ComputeRadarRunStats(run, truth ? &*truth : nullptr);
    std::printf("%s\n", (flags->json ? stats.ToJson() : stats.ToString()).c_str());
    context.exit_code = 0;
  });
}

}  // namespace millimap::tools
