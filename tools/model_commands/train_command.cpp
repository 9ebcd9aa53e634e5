// `millimap train`: the reconstruction cGAN on a pix2pixHD-layout training set, or the upsampler
// on a RadarHD-layout one (tools/training/training_job.h).
//
//   millimap train --data DS --config configs/train/default.yaml --out MODEL_DIR
//                  [--resume] [--threads N] [--seed S] [--target lidar|truth]
//                  [--max-steps N] [--max-minutes M] [--feature-network DIR]
//                  [--world-size N --rank R --master ADDR:PORT]
//
// Data-parallel: start the same command once per process; --world-size, --rank and --master
// default to torchrun's WORLD_SIZE, RANK, MASTER_ADDR and MASTER_PORT. --resume continues
// MODEL_DIR from its checkpoint with the config in its sidecar.

#include <memory>
#include <string>

#include "tools/cli/number_checks.h"
#include "tools/cli/threads_flag.h"
#include "tools/model_commands/model_commands.h"
#include "tools/training/training_job.h"

namespace millimap::tools {

void AddTrainCommand(CLI::App& app, CommandContext& /*context*/) {
  auto flags = std::make_shared<training::TrainingJobOptions>();
  CLI::App* cmd = app.add_subcommand(
      "train",
      "Train the reconstruction cGAN (radar + trajectory -> map), or on RadarHD-layout pairs the "
      "upsampler, on a training set");
  cmd->add_option("--data", flags->data, "Training set (millimap dataset)")->required();
  cmd->add_option("--config", flags->config,
                  "Training config (default: configs/train/default.yaml; RadarHD-layout data: "
                  "configs/train/upsampler.yaml)");
  cmd->add_option("--out", flags->out, "Model directory (weights + model.yaml)")->required();
  cmd->add_flag("--resume", flags->resume, "Continue the training in --out from its checkpoint");
  AddThreadsFlag(cmd, &flags->threads, "Threads of this process (default: the config's)");
  cmd->add_option("--seed", flags->seed, "Seed (default: the config's)")->check(AtLeast(0));
  cmd->add_option("--target", flags->target, "Target: lidar (default) or truth");
  cmd->add_option("--max-steps", flags->max_steps, "Stop after this many steps in all")
      ->check(AtLeast(0));
  cmd->add_option("--max-minutes", flags->max_minutes, "Stop after this many minutes")
      ->check(AtLeast(0));
  cmd->add_option("--feature-network", flags->feature_network,
                  "Perceptual feature network (millimap train-features) instead of the config's");
  cmd->add_option("--world-size", flags->world_size, "Processes in all (default $WORLD_SIZE or 1)")
      ->check(AtLeast(1));
  cmd->add_option("--rank", flags->rank, "This process's rank (default $RANK or 0)")
      ->check(AtLeast(0));
  cmd->add_option("--master", flags->master,
                  "Rank 0's ADDR:PORT (default $MASTER_ADDR:$MASTER_PORT or 127.0.0.1:29500)");
  cmd->callback([flags] { training::RunTrainingJob(*flags); });
}

}  // namespace millimap::tools
