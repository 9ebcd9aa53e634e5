// `millimap reconstruct`: a run's dense map from its radar (models/reconstruction/
// map_reconstruction.h): the radar grid, overlapping patches over what it saw (or along the
// trajectory), the network, the patches' votes weighted towards their centres.
// Works on any Recording, simulated or imported. Writes a ROS map (map.yaml + map.png).
//
//   millimap reconstruct --run RUN [--model MODEL_DIR] --out map.yaml [--poses odom|truth]
//                        [--cover trajectory|observed] [--overlap F] [--radar-out radar.yaml]
//                        [--threads N]

#include <memory>
#include <string>

#include "models/reconstruction/map_reconstruction.h"
#include "models/reconstruction/reconstruction_model.h"
#include "sim/core/log.h"
#include "sim/core/progress.h"
#include "sim/core/ros_map_io.h"
#include "sim/recording/recording_reader.h"
#include "tools/cli/number_checks.h"
#include "tools/cli/threads_flag.h"
#include "tools/config/config_paths.h"
#include "tools/config/train_config.h"
#include "tools/model_commands/model_commands.h"

namespace millimap::tools {

void AddReconstructCommand(CLI::App& app, CommandContext& /*context*/) {
  struct Flags {
    std::string run, model = DefaultModelDir(), out, radar_out, poses = "odom",
                     cover = models::ToString(models::MapReconstructionOptions{}.cover);
    double resolution = 0.1, radius = 6.0, overlap = models::MapReconstructionOptions{}.overlap;
    int threads = 2;
    bool allow_incomplete = false;
  };
  auto flags = std::make_shared<Flags>();
  CLI::App* cmd = app.add_subcommand(
      "reconstruct", "Reconstruct a run's dense map from its radar with a trained model");
  cmd->add_option("--run", flags->run, "Recording directory")->required();
  cmd->add_option("--model", flags->model,
                  "Model directory (default: the shipped one, models/pretrained/reconstruction)");
  cmd->add_option("--out", flags->out, "Output map YAML; the PNG image is written beside it")
      ->required();
  cmd->add_option("--radar-out", flags->radar_out, "Also write the padded radar grid here");
  cmd->add_option("--poses", flags->poses, "Poses: odom (odometry, default) or truth");
  cmd->add_option(
      "--cover", flags->cover,
      "Patches: observed (every tile the radar saw, default) or trajectory (along the path, "
      "the paper's, no overlap)");
  cmd->add_option("--overlap", flags->overlap,
                  "Observed cover: fraction of a side neighbouring patches share, each cell "
                  "voted on by every patch over it (default 0.5, the training tiles')")
      ->check(Between(0, 0.95));
  cmd->add_option("--resolution", flags->resolution, "Cell size, m (default 0.1)")->check(Above(0));
  cmd->add_option("--radius", flags->radius, "Radar sensing radius, m (default 6)")
      ->check(Above(0));
  AddThreadsFlag(cmd, &flags->threads, "Inference threads");
  AddAllowIncompleteFlag(cmd, &flags->allow_incomplete);
  cmd->callback([flags] {
    const models::ModelSidecar sidecar =
        config::LoadModelSidecar(flags->model, models::ModelKind::kReconstruction);
    const models::ReconstructionModel model =
        models::ReconstructionModel::Load(flags->model, sidecar);
    models::ReconstructionModel::SetThreads(flags->threads);
    mapping::RecordingMapOptions map_options;
    map_options.poses = mapping::ParsePoseSource(flags->poses, "--poses");
    map_options.resolution = flags->resolution;
    map_options.radar_sensing_radius = flags->radius;
    models::MapReconstructionOptions options;
    options.cover = models::ParsePatchCover(flags->cover, "--cover");
    options.overlap = flags->overlap;
    const RecordingReader reader =
        RecordingReader::Open(flags->run, AllowIncomplete(flags->allow_incomplete));
    Progress progress("reconstruct " + flags->run + ": radar frames", reader.num_radar_frames());
    const models::RunReconstruction result =
        models::ReconstructRecording(reader, map_options, model, options, &progress);
    progress.Finish();
    SaveRosMap(flags->out, result.reconstruction.map, "png");
    if (!flags->radar_out.empty()) SaveRosMap(flags->radar_out, result.radar, "png");
    MM_LOG_INFO("{}: {} -> {}", flags->run, result.reconstruction.ToString(), flags->out);
  });
}

}  // namespace millimap::tools
