// `millimap radar fit-occupancy --run RUN [--run RUN ...] [--poses odom|truth] [--json]`: the
// radar's inverse sensor model learnt against the lidar (mapping/inverse_model_fit.h). Each run
// is mapped twice from the same poses, by its radar and by its lidar; the radar grid's hits and
// passes are counted under the lidar map's occupied and free cells, summed over the runs, and
// fitted to prob_hit and prob_miss, the keys of RecordingMapOptions::radar_model.

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "mapping/inverse_model_fit.h"
#include "mapping/recording_mapper.h"
#include "sim/core/json.h"
#include "sim/core/log.h"
#include "sim/recording/recording_reader.h"
#include "tools/commands/commands.h"

namespace millimap::tools {

void AddRadarFitOccupancyCommand(CLI::App& app, CommandContext& /*context*/) {
  CLI::App* radar = CommandGroup(app, "radar", "Radar model: configurations and signal chain");
  CLI::App* cmd = radar->add_subcommand(
      "fit-occupancy",
      "Learn the radar map's inverse sensor model (prob_hit, prob_miss) against the lidar maps "
      "of runs with both sensors");
  struct Flags {
    std::vector<std::string> runs;
    std::string poses = "odom";
    bool json = false;
  };
  auto flags = std::make_shared<Flags>();
  cmd->add_option("--run", flags->runs, "Recording directory with radar and lidar (repeatable)")
      ->required();
  cmd->add_option("--poses", flags->poses, "Poses for both maps: odom (default) or truth");
  cmd->add_flag("--json", flags->json, "Print the counts and the fit as JSON");
  cmd->callback([flags] {
    mapping::RecordingMapOptions options;
    options.poses = mapping::ParsePoseSource(flags->poses, "--poses");
    mapping::InverseModelCounts total;
    for (const std::string& run : flags->runs) {
      const mapping::InverseModelCounts counts =
          mapping::CountRadarEventsAgainstLidar(RecordingReader::Open(run), options);
      MM_LOG_INFO("{}: {}", run, counts.ToString());
      total.Add(counts);
    }
    const mapping::OccupancyModel fitted = mapping::FitInverseModel(total, options.radar_model);
    if (flags->json) {
      const Json json = {{"runs", flags->runs.size()},
                         {"occupied_cells", total.occupied_cells},
                         {"free_cells", total.free_cells},
                         {"occupied_hits", total.occupied_hits},
                         {"occupied_passes", total.occupied_passes},
                         {"free_hits", total.free_hits},
                         {"free_passes", total.free_passes},
                         {"p_hit_given_occupied", total.HitShareOccupied()},
                         {"p_hit_given_free", total.HitShareFree()},
                         {"prob_hit", fitted.prob_hit},
                         {"prob_miss", fitted.prob_miss}};
      std::printf("%s\n", JsonLine(json).c_str());
      return;
    }
    std::printf("%zu runs, %s\n", flags->runs.size(), total.ToString().c_str());
    std::printf("p(hit | occupied) %.4f, p(hit | free) %.5f\n", total.HitShareOccupied(),
                total.HitShareFree());
    std::printf("prob_hit %.4f (log-odds %+.3f), prob_miss %.4f (log-odds %+.3f)\n",
                fitted.prob_hit, mapping::LogOdds(fitted.prob_hit), fitted.prob_miss,
                mapping::LogOdds(fitted.prob_miss));
  });
}

}  // namespace millimap::tools
