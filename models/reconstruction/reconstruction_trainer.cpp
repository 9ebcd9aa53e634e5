// TrainReconstruction (training.h): the cGAN's training loop over one or several processes.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "models/map_prior_loss.h"
#include "models/reconstruction/checkpoint.h"
#include "models/reconstruction/data_parallel.h"
#include "models/reconstruction/discriminator.h"
#include "models/reconstruction/feature_network.h"
#include "models/reconstruction/gan_losses.h"
#include "models/reconstruction/generator.h"
#include "models/reconstruction/patch_dataset.h"
#include "models/reconstruction/patch_scoring.h"
#include "models/reconstruction/training.h"
#include "models/reconstruction/training_common.h"
#include "models/reconstruction/training_loop.h"
#include "sim/core/error.h"
#include "sim/core/log.h"
#include "sim/core/progress.h"

namespace millimap::models {
namespace {

// The learning rate at `progress` in [0, 1] of the schedule: constant, then falling linearly
// to 0 over the last decay_epochs / (epochs + decay_epochs) (pix2pixHD's niter, niter_decay).
double ScheduledRate(const TrainOptions& o, double progress) {
  const double decay = static_cast<double>(o.decay_epochs) / (o.epochs + o.decay_epochs);
  if (decay <= 0) return o.learning_rate;
  return o.learning_rate * std::clamp((1.0 - progress) / decay, 0.0, 1.0);
}

// Adds the wall seconds since its last lap to one stage of `*times` (nothing when it is null).
class StageClock {
 public:
  explicit StageClock(TrainingStepTimes* times) : times_(times), last_(Clock::now()) {}
  void Lap(double TrainingStepTimes::*stage) {
    if (times_ == nullptr) return;
    const Clock::time_point now = Clock::now();
    times_->*stage += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }

 private:
  using Clock = std::chrono::steady_clock;
  TrainingStepTimes* times_;
  Clock::time_point last_;
};

// Turns the gradients of every parameter of `module` on or off.
void RequireGradients(torch::nn::Module& module, bool on) {
  for (auto& p : module.parameters()) p.requires_grad_(on);
}

class ReconstructionTrainer {
 public:
  // Trains on `data`, loaded from run.dataset_dir (or made in memory for TimeTrainingSteps).
  ReconstructionTrainer(const TrainOptions& options, const TrainRun& run, PatchDataset data)
      : o_(options), run_(run), group_(run.distributed), data_(std::move(data)) {
    torch::set_num_threads(o_.threads);
    torch::manual_seed(o_.seed);
    const int world = group_.world_size();
    RequireInput(o_.batch % world == 0, "--world-size",
                 "the batch of " + std::to_string(o_.batch) + " does not split evenly over " +
                     std::to_string(world) + " processes");
    generator_ = MakeGenerator(o_.generator);
    const bool gan = o_.loss.gan > 0;
    if (gan) {
      discriminator_ = MultiscaleDiscriminator(
          o_.discriminator, o_.generator.input_channels + o_.generator.output_channels);
    }
    if (o_.loss.perceptual > 0) {
      LoadModule(*features_, o_.loss.feature_network + "/" + kFeatureNetworkFile,
                 "feature network");
      RequireGradients(*features_, false);
    }
    prior_kernels_ = o_.loss.prior_kernels == PriorKernels::kEdge ? EdgeDetectorKernels()
                                                                  : LineDetectorKernels();
    const auto adam = [this](double lr) {
      return torch::optim::AdamOptions(lr).betas({o_.beta1, o_.beta2});
    };
    g_optimizer_ = std::make_unique<torch::optim::Adam>(generator_->parameters(),
                                                        adam(o_.learning_rate));
    if (gan) {
      d_optimizer_ = std::make_unique<torch::optim::Adam>(discriminator_->parameters(),
                                                          adam(o_.learning_rate));
    }
    steps_per_epoch_ = data_.train.size() / o_.batch;
    order_ = EpochOrder(data_.train.size(), o_.seed);
    RequireInput(steps_per_epoch_ > 0, run.dataset_dir,
                 "has " + std::to_string(data_.train.size()) +
                     " train pairs, fewer than one batch (" + std::to_string(o_.batch) + ")");
    total_steps_ = steps_per_epoch_ * (o_.epochs + o_.decay_epochs);
    sidecar_ = NewSidecar(run, data_);
    sidecar_.kind = ModelKind::kReconstruction;
    sidecar_.options = o_;
    sidecar_.world_size = world;
    sidecar_.progress.total_steps = total_steps_;
    if (run.resume != nullptr) {
      Resume(*run.resume);
    } else {
      group_.Broadcast(generator_->parameters());
      if (gan) group_.Broadcast(discriminator_->parameters());
    }
  }

  ModelSidecar Run() {
    const TrainingSchedule schedule{steps_per_epoch_, total_steps_, o_.max_minutes, o_.max_steps,
                                    sidecar_.progress.elapsed_s};
    TrainingHooks hooks;
    hooks.broadcast = [this](double v) { return group_.BroadcastScalar(v); };
    hooks.rate = [this](double at) { return ScheduledRate(o_, at); };
    hooks.step = [this](double rate, double* loss_g, double* loss_d) {
      Step(order_.Shard(step_, steps_per_epoch_, o_.batch, group_.rank(), group_.world_size()),
           rate, loss_g, loss_d);
    };
    hooks.detail = [](double loss_g, double loss_d, double rate) {
      char text[96];
      std::snprintf(text, sizeof text, "G %.4g D %.4g lr %.3g", loss_g, loss_d, rate);
      return std::string(text);
    };
    hooks.end_epoch = [this](double loss_g, double loss_d, int64_t steps, double elapsed) {
      EndEpoch(loss_g, loss_d, steps, elapsed);
    };
    hooks.mark = [this](bool finished) { sidecar_.progress.finished = finished; };
    hooks.rewrite = [this] { Checkpoint(sidecar_.progress.elapsed_s); };
    RunTrainingLoop(schedule, hooks, group_.is_root(), "train " + run_.out_dir, &step_);
    return sidecar_;
  }

  // `steps` steps at the full rate, each stage's wall time added to `*times`.
  void TimeSteps(int64_t steps, TrainingStepTimes* times) {
    for (int64_t i = 0; i < steps; ++i, ++step_) {
      double loss_g = 0, loss_d = 0;
      Step(order_.Shard(step_, steps_per_epoch_, o_.batch, group_.rank(), group_.world_size()),
           o_.learning_rate, &loss_g, &loss_d, times);
      if (times != nullptr) ++times->steps;
    }
  }

 private:
  void Step(const std::vector<int64_t>& indices, double rate, double* loss_g, double* loss_d,
            TrainingStepTimes* times = nullptr) {
    using T = TrainingStepTimes;
    StageClock clock(times);
    SetLearningRate(*g_optimizer_, rate);
    const bool truth = o_.target == TrainTarget::kTruth;
    const torch::Tensor s = InputBatch(data_.train, indices, o_.generator.input_channels);
    const torch::Tensor x = TargetBatch(data_.train, indices, truth);
    clock.Lap(&T::batch_s);
    const torch::Tensor fake = generator_->forward(s);
    clock.Lap(&T::generator_s);
    const LossOptions& w = o_.loss;
    torch::Tensor g_loss = torch::zeros({});
    MultiscaleFeatures real;
    if (w.gan > 0) {
      real = discriminator_->forward(torch::cat({s, x}, 1));
      // The generator's loss needs the gradient through the discriminator's input, not its
      // weights' (which pix2pixHD computes and then zeroes): frozen until the backward is done.
      RequireGradients(*discriminator_, false);
      const MultiscaleFeatures judged = discriminator_->forward(torch::cat({s, fake}, 1));
      g_loss = g_loss + w.gan * LeastSquaresGanLoss(judged, /*real=*/true);
      if (w.feature_matching > 0) {
        g_loss = g_loss + w.feature_matching *
                              FeatureMatchingLoss(judged, real, o_.discriminator.layers);
      }
      clock.Lap(&T::gan_s);
    }
    if (w.perceptual > 0) {
      g_loss = g_loss + w.perceptual * PerceptualLoss(features_, fake, x);
      clock.Lap(&T::perceptual_s);
    }
    if (w.prior > 0) g_loss = g_loss + w.prior * KernelPriorLoss(fake, x, prior_kernels_);
    if (w.l1 > 0) g_loss = g_loss + w.l1 * torch::l1_loss(fake, x);
    clock.Lap(&T::prior_s);
    g_optimizer_->zero_grad();
    g_loss.backward();
    if (w.gan > 0) RequireGradients(*discriminator_, true);
    group_.AverageGradients(generator_->parameters());
    g_optimizer_->step();
    *loss_g = g_loss.item<double>();
    clock.Lap(&T::generator_update_s);
    if (w.gan <= 0) return;
    SetLearningRate(*d_optimizer_, rate);
    const MultiscaleFeatures judged = discriminator_->forward(torch::cat({s, fake.detach()}, 1));
    const torch::Tensor d_loss =
        0.5 * (LeastSquaresGanLoss(judged, /*real=*/false) + LeastSquaresGanLoss(real, true));
    d_optimizer_->zero_grad();
    d_loss.backward();
    group_.AverageGradients(discriminator_->parameters());
    d_optimizer_->step();
    *loss_d = d_loss.item<double>();
    clock.Lap(&T::discriminator_update_s);
  }

  // The epoch's mean losses over its `steps` steps (the validation says how many pairs).
  void EndEpoch(double loss_g, double loss_d, int64_t /*steps*/, double elapsed) {
    if (!group_.is_root()) return;
    EpochMetrics m;
    m.epoch = static_cast<int>(step_ / steps_per_epoch_);
    m.step = step_;
    m.loss_g = loss_g;
    m.loss_d = loss_d;
    m.elapsed_s = elapsed;
    const std::vector<int64_t> validation = EvenlySpaced(data_.test.size(), o_.validation_patches);
    if (validation.empty()) {
      MM_LOG_WARN("{}: no test pairs, so no validation", run_.dataset_dir);
    } else {
      const PatchScores scores =
          ScoreGenerator(*generator_, o_.generator.input_channels, data_.test, validation,
                         o_.target == TrainTarget::kTruth);
      m.val_iou_occupied = scores.pooled_iou;
      m.val_patch_iou = scores.mean_patch_iou;
    }
    MM_LOG_INFO("epoch {} (step {}): loss G {:.4g}, D {:.4g}; validation IoU {:.4f} pooled, "
                "{:.4f} per patch ({} test pairs)",
                m.epoch, m.step, m.loss_g, m.loss_d, m.val_iou_occupied, m.val_patch_iou,
                validation.size());
    sidecar_.metrics.push_back(m);
    Checkpoint(elapsed);
  }

  // Rank 0 writes the weights and then the sidecar.
  void Checkpoint(double elapsed) {
    if (!group_.is_root()) return;
    sidecar_.progress.epoch = static_cast<int>(step_ / steps_per_epoch_);
    sidecar_.progress.step = step_;
    sidecar_.progress.elapsed_s = elapsed;
    TrainingState state{generator_.get(), discriminator_ ? discriminator_.get() : nullptr,
                        g_optimizer_.get(), d_optimizer_.get(), step_};
    WriteModelDirectory(run_.out_dir, sidecar_, [&](const std::string& dir) {
      SaveTrainingState(state, dir + "/" + kTrainingStateFile);
      SaveModule(*generator_, dir + "/" + kGeneratorFile);
    });
  }

  void Resume(const ModelSidecar& from) {
    RequireInput(from.dataset.manifest_fnv1a == data_.manifest_fnv1a, run_.dataset_dir,
                 "is not the dataset " + run_.out_dir + " was trained on (" + from.dataset.path +
                     ", manifest " + from.dataset.manifest_fnv1a + ")");
    TrainingState state{generator_.get(), discriminator_ ? discriminator_.get() : nullptr,
                        g_optimizer_.get(), d_optimizer_.get(), 0};
    step_ = LoadTrainingState(state, run_.out_dir + "/" + kTrainingStateFile);
    sidecar_.progress = from.progress;
    sidecar_.progress.step = step_;
    sidecar_.progress.total_steps = total_steps_;
    for (const EpochMetrics& m : from.metrics) {
      if (m.step <= step_) sidecar_.metrics.push_back(m);
    }
  }

  TrainOptions o_;
  TrainRun run_;
  DataParallelGroup group_;
  PatchDataset data_;
  std::shared_ptr<Generator> generator_;
  MultiscaleDiscriminator discriminator_{nullptr};
  FeatureNetwork features_;
  torch::Tensor prior_kernels_;
  std::unique_ptr<torch::optim::Adam> g_optimizer_, d_optimizer_;
  int64_t steps_per_epoch_ = 0, total_steps_ = 0, step_ = 0;
  EpochOrder order_{0, 0};
  ModelSidecar sidecar_;
};

}  // namespace

ModelSidecar TrainReconstruction(const TrainOptions& options, const TrainRun& run) {
  std::string error;
  RequireInput(options.IsValid(&error), "training options", error);
  return GuardTorch([&] {
    PatchDataset data = LoadPatchDataset(run.dataset_dir, options.generator.patch_size,
                                         options.target == TrainTarget::kTruth, options.threads);
    return ReconstructionTrainer(options, run, std::move(data)).Run();
  });
}

TrainingStepTimes TimeTrainingSteps(const TrainOptions& options, int pairs, int warmup, int steps) {
  std::string error;
  RequireInput(options.IsValid(&error), "training options", error);
  RequireInput(pairs >= options.batch, "--pairs",
               "expected at least one batch (" + std::to_string(options.batch) + ")");
  RequireInput(warmup >= 0 && steps >= 1, "--steps", "expected at least 1 step timed");
  TrainingStepTimes times;
  GuardTorch([&] {
    torch::manual_seed(options.seed);
    TrainRun run;
    run.dataset_dir = "(random pairs in memory)";
    ReconstructionTrainer trainer(options, run,
                                  RandomPatchDataset(pairs, options.generator.patch_size));
    trainer.TimeSteps(warmup, nullptr);
    trainer.TimeSteps(steps, &times);
    return ModelSidecar{};
  });
  return times;
}

}  // namespace millimap::models
