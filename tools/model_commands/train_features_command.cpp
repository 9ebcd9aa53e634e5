// `millimap train-features`: the perceptual loss's feature network, a denoising autoencoder of
// the training set's target maps (models/reconstruction/feature_network.h).
//
//   millimap train-features --data DS --out FEATURES_DIR [--config configs/train/features.yaml]
//                           [--threads N] [--max-steps N]

#include <memory>
#include <string>

#include "millimap_version.h"
#include "models/reconstruction/training.h"
#include "sim/core/log.h"
#include "tools/cli/number_checks.h"
#include "tools/cli/threads_flag.h"
#include "tools/config/config_paths.h"
#include "tools/config/train_config.h"
#include "tools/model_commands/model_commands.h"

namespace millimap::tools {

void AddTrainFeaturesCommand(CLI::App& app, CommandContext& /*context*/) {
  struct Flags {
    std::string data, out, config;
    int threads = 0;
    int max_steps = -1;
  };
  auto flags = std::make_shared<Flags>();
  CLI::App* cmd = app.add_subcommand(
      "train-features", "Train the perceptual loss's feature network on a training set's maps");
  cmd->add_option("--data", flags->data, "Training set (millimap dataset)")->required();
  cmd->add_option("--out", flags->out, "Model directory (features.pt + model.yaml)")->required();
  cmd->add_option("--config", flags->config, "Config (default: configs/train/features.yaml)");
  AddThreadsFlag(cmd, &flags->threads, "Threads (default: the config's)");
  cmd->add_option("--max-steps", flags->max_steps, "Stop after this many steps")->check(AtLeast(0));
  cmd->callback([flags] {
    models::FeatureTrainOptions options = config::LoadFeatureTrainConfig(
        flags->config.empty() ? config::BundledConfig("train/features.yaml") : flags->config);
    if (flags->threads > 0) options.threads = flags->threads;
    if (flags->max_steps >= 0) options.max_steps = flags->max_steps;
    models::TrainRun run;
    run.dataset_dir = flags->data;
    run.out_dir = flags->out;
    run.code_version = std::string(MILLIMAP_VERSION) + " " + MILLIMAP_GIT_HASH;
    const models::ModelSidecar done = models::TrainFeatureNetwork(options, run);
    MM_LOG_INFO("{}: {} steps in {:.0f} s, restored occupied IoU {:.4f}", flags->out,
                done.progress.step, done.progress.elapsed_s,
                done.metrics.empty() ? 0.0 : done.metrics.back().val_iou_occupied);
  });
}

}  // namespace millimap::tools
