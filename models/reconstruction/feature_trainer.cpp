// TrainFeatureNetwork (training.h): the denoising autoencoder behind the perceptual loss.

#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "models/reconstruction/checkpoint.h"
#include "models/reconstruction/feature_network.h"
#include "models/reconstruction/patch_dataset.h"
#include "models/reconstruction/patch_scoring.h"
#include "models/reconstruction/training.h"
#include "models/reconstruction/training_common.h"
#include "sim/core/error.h"
#include "sim/core/log.h"
#include "sim/core/progress.h"

namespace millimap::models {
namespace {

// Streams of Random(seed, .): corruption masks per step, and the held-out masks.
constexpr uint64_t kCorruptionStream = 1ull << 32;
constexpr uint64_t kValidationStream = 1ull << 33;

// Every target patch of a split: the lidar maps, then the truth maps where loaded.
torch::Tensor TargetsOf(const PatchSplit& split) {
  if (split.size() == 0) return torch::empty({0, 1, 1, 1}, torch::kUInt8);
  return split.truth.defined() ? torch::cat({split.lidar, split.truth}, 0) : split.lidar;
}

// Occupied IoU of the restored maps against the clean ones, on up to 512 held-out targets.
double RestorationIou(FeatureNetwork& network, const torch::Tensor& targets, double drop,
                      uint64_t seed) {
  const std::vector<int64_t> picked = EvenlySpaced(targets.size(0), 512);
  if (picked.empty()) return 0;
  const torch::Tensor pixels = targets.index_select(0, torch::tensor(picked, torch::kInt64));
  const torch::Tensor clean = EncodeMaps(pixels);
  torch::NoGradGuard no_grad;
  const std::vector<cv::Mat> restored =
      DecodeBatch(network->forward(CorruptMaps(clean, drop, seed, kValidationStream)));
  return ScorePatches(restored, DecodeBatch(clean)).pooled_iou;
}

ModelSidecar Train(const FeatureTrainOptions& o, const TrainRun& run) {
  torch::set_num_threads(o.threads);
  torch::manual_seed(o.seed);
  const bool with_truth = std::filesystem::is_directory(run.dataset_dir + "/train_truth");
  const PatchDataset data = LoadPatchDataset(run.dataset_dir, 64, with_truth, o.threads);
  const torch::Tensor train = TargetsOf(data.train), test = TargetsOf(data.test);
  const int64_t steps_per_epoch = train.size(0) / o.batch;
  RequireInput(steps_per_epoch > 0, run.dataset_dir,
               "has " + std::to_string(train.size(0)) + " target patches, fewer than one batch (" +
                   std::to_string(o.batch) + ")");
  const double occupied_weight = o.balance_occupied ? OccupiedBalanceWeight(train) : 1.0;
  MM_LOG_INFO("features: {} train targets, occupied cells weighted {:.2f}", train.size(0),
              occupied_weight);
  int64_t total = steps_per_epoch * o.epochs;
  if (o.max_steps > 0) total = std::min<int64_t>(total, o.max_steps);

  FeatureNetwork network;
  torch::optim::Adam optimizer(network->parameters(), torch::optim::AdamOptions(o.learning_rate));
  ModelSidecar sidecar = NewSidecar(run, data);
  sidecar.kind = ModelKind::kFeatures;
  sidecar.feature_options = o;
  sidecar.progress.total_steps = total;
  const auto start = std::chrono::steady_clock::now();
  Progress progress("train-features " + run.out_dir, static_cast<size_t>(total));
  double loss_sum = 0;
  std::vector<int64_t> order;
  for (int64_t step = 0; step < total; ++step) {
    if (step % steps_per_epoch == 0) {
      order = ShuffledOrder(train.size(0), o.seed, static_cast<uint64_t>(step / steps_per_epoch));
    }
    const int64_t first = (step % steps_per_epoch) * o.batch;
    const std::vector<int64_t> indices(order.begin() + first, order.begin() + first + o.batch);
    const torch::Tensor clean =
        EncodeMaps(train.index_select(0, torch::tensor(indices, torch::kInt64)));
    const torch::Tensor noisy =
        CorruptMaps(clean, o.drop_fraction, o.seed, kCorruptionStream + step);
    const torch::Tensor loss = RestorationLoss(network->forward(noisy), clean, occupied_weight);
    optimizer.zero_grad();
    loss.backward();
    optimizer.step();
    loss_sum += loss.item<double>();
    char detail[48];
    std::snprintf(detail, sizeof detail, "loss %.4g", loss.item<double>());
    progress.SetDetail(detail);
    progress.Advance();
    const bool epoch_end = (step + 1) % steps_per_epoch == 0 || step + 1 == total;
    if (!epoch_end) continue;
    EpochMetrics m;
    m.epoch = static_cast<int>((step + 1 + steps_per_epoch - 1) / steps_per_epoch);
    m.step = step + 1;
    const int64_t steps_in_epoch = step % steps_per_epoch + 1;
    m.loss_g = loss_sum / steps_in_epoch;
    m.val_iou_occupied = RestorationIou(network, test, o.drop_fraction, o.seed);
    m.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    MM_LOG_INFO("features epoch {}: loss {:.4g}, restored occupied IoU {:.4f} on test targets",
                m.epoch, m.loss_g, m.val_iou_occupied);
    loss_sum = 0;
    sidecar.metrics.push_back(m);
    sidecar.progress = {m.epoch, m.step, total, m.elapsed_s, m.step == total};
    WriteModelDirectory(run.out_dir, sidecar, [&](const std::string& dir) {
      SaveModule(*network, dir + "/" + kFeatureNetworkFile);
    });
  }
  progress.Finish();
  return sidecar;
}

}  // namespace

ModelSidecar TrainFeatureNetwork(const FeatureTrainOptions& options, const TrainRun& run) {
  std::string error;
  RequireInput(options.IsValid(&error), "feature training options", error);
  return GuardTorch([&] { return Train(options, run); });
}

}  // namespace millimap::models
