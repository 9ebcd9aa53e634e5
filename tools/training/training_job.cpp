#include "tools/training/training_job.h"

#include <cstdlib>
#include <filesystem>

#include "millimap_version.h"
#include "models/options/train_option_fields.h"
#include "models/reconstruction/training.h"
#include "models/upsampler/upsampling.h"
#include "sim/core/error.h"
#include "sim/core/log.h"
#include "tools/config/config_paths.h"
#include "tools/config/train_config.h"

namespace millimap::training {
namespace {

// An environment variable as an integer, or `fallback` when unset.
int EnvironmentInt(const char* name, int fallback) {
  const char* value = std::getenv(name);
  if (value == nullptr || *value == '\0') return fallback;
  char* end = nullptr;
  const long parsed = std::strtol(value, &end, 10);
  RequireInput(*end == '\0', std::string("$") + name,
               "expected an integer, got '" + std::string(value) + "'");
  return static_cast<int>(parsed);
}

}  // namespace

models::DistributedOptions DistributedFromFlags(const TrainingJobOptions& flags) {
  models::DistributedOptions d;
  d.world_size = flags.world_size > 0 ? flags.world_size : EnvironmentInt("WORLD_SIZE", 1);
  d.rank = flags.rank >= 0 ? flags.rank : EnvironmentInt("RANK", 0);
  std::string master = flags.master;
  if (master.empty()) {
    const char* addr = std::getenv("MASTER_ADDR");
    const char* port = std::getenv("MASTER_PORT");
    master = std::string(addr ? addr : "127.0.0.1") + ":" + (port ? port : "29500");
  }
  const size_t colon = master.rfind(':');
  RequireInput(colon != std::string::npos && colon > 0, "--master",
               "expected ADDR:PORT, got '" + master + "'");
  d.master_addr = master.substr(0, colon);
  char* end = nullptr;
  d.master_port = static_cast<int>(std::strtol(master.c_str() + colon + 1, &end, 10));
  RequireInput(*end == '\0', "--master", "expected a port number after ':', got '" + master + "'");
  std::string error;
  RequireInput(d.IsValid(&error), "--world-size/--rank/--master", error);
  return d;
}

namespace {

// The sidecar of the run --resume continues; a run killed before its first epoch's checkpoint
// has none, and a clear line says so.
models::ModelSidecar SidecarToResume(const std::string& out, models::ModelKind kind) {
  RequireInput(std::filesystem::is_regular_file(models::SidecarPath(out)), out,
               std::string("nothing to resume: no ") + models::kModelSidecarFile +
                   ", the run stopped before its first epoch's checkpoint; train it again "
                   "without --resume");
  return config::LoadModelSidecar(out, kind);
}

// The options a job trains with: on --resume those of the run's sidecar (kept in `resumed`, which
// `run` then points at); else the config's (the flag's file or the bundled `bundled`, read by
// `load`) with the flag's seed over them. The flags' threads and limits go over either.
template <typename Options>
Options JobOptions(const TrainingJobOptions& flags, models::ModelKind kind,
                   Options models::ModelSidecar::*sidecar_options, const char* bundled,
                   Options (*load)(const std::string&), models::ModelSidecar* resumed,
                   models::TrainRun* run) {
  Options options;
  if (flags.resume) {
    RequireInput(flags.config.empty(), "--config",
                 "not with --resume: the run goes on with the config of its sidecar");
    *resumed = SidecarToResume(flags.out, kind);
    run->resume = resumed;
    options = resumed->*sidecar_options;
  } else {
    options = load(flags.config.empty() ? config::BundledConfig(bundled) : flags.config);
    if (flags.seed >= 0) options.seed = static_cast<uint64_t>(flags.seed);
  }
  if (flags.threads > 0) options.threads = flags.threads;
  if (flags.max_steps >= 0) options.max_steps = flags.max_steps;
  if (flags.max_minutes >= 0) options.max_minutes = flags.max_minutes;
  return options;
}

template <typename Options>
void RequireValid(const Options& options, const TrainingJobOptions& flags) {
  std::string error;
  RequireInput(options.IsValid(&error), flags.config.empty() ? "training options" : flags.config,
               error);
}

void RunTrainUpsampler(const TrainingJobOptions& flags, models::TrainRun run) {
  RequireInput(flags.target.empty() && flags.feature_network.empty(), "--target",
               "not for the upsampler (a RadarHD-layout dataset): its target is the lidar label");
  models::ModelSidecar resumed;
  const models::UpsamplerTrainOptions options =
      JobOptions(flags, models::ModelKind::kUpsampler, &models::ModelSidecar::upsampler_options,
                 "train/upsampler.yaml", &config::LoadUpsamplerTrainConfig, &resumed, &run);
  RequireValid(options, flags);
  const models::ModelSidecar done = models::TrainUpsampler(options, run);
  if (run.distributed.rank == 0) {
    const models::EpochMetrics last =
        done.metrics.empty() ? models::EpochMetrics{} : done.metrics.back();
    MM_LOG_INFO(
        "{}: {} steps in {:.0f} s, validation median Chamfer {:.3f} m, modified "
        "Hausdorff {:.3f} m at threshold {:.2f}{}",
        flags.out, done.progress.step, done.progress.elapsed_s, last.val_chamfer_m,
        last.val_modified_hausdorff_m, done.threshold,
        done.progress.finished ? "" : " (stopped early; --resume continues)");
  }
}

}  // namespace

void RunTrainingJob(const TrainingJobOptions& flags) {
  RequireInput(!flags.data.empty(), "--data", "expected the training set (millimap dataset)");
  RequireInput(!flags.out.empty(), "--out", "expected the model directory");
  models::TrainRun run;
  run.dataset_dir = flags.data;
  run.out_dir = flags.out;
  run.distributed = DistributedFromFlags(flags);
  run.code_version = std::string(MILLIMAP_VERSION) + " " + MILLIMAP_GIT_HASH;
  if (models::IsRadarhdDataset(flags.data)) {
    RunTrainUpsampler(flags, run);
    return;
  }
  models::ModelSidecar resumed;
  models::TrainOptions options =
      JobOptions(flags, models::ModelKind::kReconstruction, &models::ModelSidecar::options,
                 "train/default.yaml", &config::LoadTrainConfig, &resumed, &run);
  if (!flags.resume) {
    if (!flags.target.empty()) {
      options.target = models::ParseWord(models::TrainTargetWords(), flags.target, "--target");
    }
    if (!flags.feature_network.empty()) options.loss.feature_network = flags.feature_network;
  }
  if (options.loss.perceptual > 0) {
    // Fails with one line when the feature network's directory or sidecar is missing.
    config::LoadModelSidecar(options.loss.feature_network, models::ModelKind::kFeatures);
  }
  RequireValid(options, flags);
  const models::ModelSidecar done = models::TrainReconstruction(options, run);
  if (run.distributed.rank == 0) {
    const double iou = done.metrics.empty() ? 0.0 : done.metrics.back().val_iou_occupied;
    MM_LOG_INFO("{}: {} steps in {:.0f} s, validation occupied IoU {:.4f}{}", flags.out,
                done.progress.step, done.progress.elapsed_s, iou,
                done.progress.finished ? "" : " (stopped early; --resume continues)");
  }
}

}  // namespace millimap::training
