#include "tools/experiments/model_benchmarks.h"

#include <algorithm>
#include <chrono>
#include <functional>
#include <vector>

#include "models/reconstruction/reconstruction_model.h"
#include "models/reconstruction/training.h"
#include "models/semantic/surface_model.h"
#include "models/upsampler/upsampling.h"
#include "sim/core/error.h"
#include "sim/core/random.h"
#include "sim/core/ros_map.h"
#include "tools/config/train_config.h"

namespace millimap::experiments {
namespace {

// Wall seconds of one call of `run`: the one clock of the three benchmarks.
double SecondsOf(const std::function<void()>& run) {
  const auto start = std::chrono::steady_clock::now();
  run();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

struct BenchPatches {
  std::vector<cv::Mat> radar, trajectory, radar_hits;
};

BenchPatches RandomPatches(int count, int size) {
  BenchPatches p;
  Random random(7);
  const uint8_t levels[3] = {kFreePixel, kOccupiedPixel, kUnknownPixel};
  for (int i = 0; i < count; ++i) {
    cv::Mat radar(size, size, CV_8UC1), trajectory(size, size, CV_8UC1, cv::Scalar(0));
    cv::Mat hits(size, size, CV_8UC1, cv::Scalar(0));
    for (int r = 0; r < size; ++r) {
      for (int c = 0; c < size; ++c) {
        radar.at<uint8_t>(r, c) = levels[random.UniformInt(0, 2)];
        if (radar.at<uint8_t>(r, c) == kOccupiedPixel) hits.at<uint8_t>(r, c) = 128;
      }
    }
    trajectory.row(size / 2).setTo(255);
    p.radar.push_back(radar);
    p.trajectory.push_back(trajectory);
    p.radar_hits.push_back(hits);
  }
  return p;
}

// The SOIs of the classify benchmark: `rows` of the model's width, seeded.
models::FeatureMatrix RandomSois(const models::SurfaceModelInfo& info, int rows) {
  models::FeatureMatrix x;
  x.rows = rows;
  x.cols = info.soi.width;
  Random random(1);
  for (int i = 0; i < x.rows; ++i) {
    for (int c = 0; c < x.cols; ++c) {
      const double mean = info.mean.empty() ? 60.0 : info.mean[c];
      const double sd = info.stddev.empty() ? 10.0 : info.stddev[c];
      x.values.push_back(static_cast<float>(random.Normal(mean, sd)));
    }
  }
  return x;
}

// Microseconds per SOI of Probabilities over the rows of `x`, `batch` rows a call.
double MicrosecondsPerSoi(const models::SurfaceModel& model, const models::FeatureMatrix& x,
                          int batch) {
  models::FeatureMatrix part;
  part.cols = x.cols;
  volatile double sink = 0;  // keeps the calls from being optimised away
  const double seconds = SecondsOf([&] {
    for (int begin = 0; begin < x.rows; begin += batch) {
      part.rows = std::min(batch, x.rows - begin);
      part.values.assign(x.row(begin), x.row(begin) + static_cast<size_t>(part.rows) * x.cols);
      sink = sink + model.Probabilities(part)[0];
    }
  });
  return 1e6 * seconds / x.rows;
}

// The upsampler's input: history + 1 seeded radar images, 11 % of their cells lit.
std::vector<cv::Mat> RandomFrames(int history) {
  Random random(7);
  std::vector<cv::Mat> frames;
  for (int k = 0; k <= history; ++k) {
    cv::Mat image(256, 64, CV_8UC1, cv::Scalar(0));
    for (int r = 0; r < image.rows; ++r) {
      for (int c = 0; c < image.cols; ++c) {
        if (random.Bernoulli(0.11)) image.at<uint8_t>(r, c) = uint8_t(random.UniformInt(1, 255));
      }
    }
    frames.push_back(image);
  }
  return frames;
}

}  // namespace

TrainBenchmark RunTrainBenchmark(const TrainBenchmarkOptions& o) {
  RequireInput(o.steps >= 1, "--steps", "expected at least 1");
  RequireInput(o.warmup >= 0, "--warmup", "expected 0 or more");
  models::TrainOptions options = config::LoadTrainConfig(o.config);
  const auto time = [&](int threads, TrainStageMs* ms) {
    options.threads = threads;
    const models::TrainingStepTimes t =
        models::TimeTrainingSteps(options, o.pairs, o.warmup, o.steps);
    const double per_step = 1e3 / static_cast<double>(t.steps);
    *ms = {t.batch_s * per_step,
           t.generator_s * per_step,
           t.gan_s * per_step,
           t.perceptual_s * per_step,
           t.prior_s * per_step,
           t.generator_update_s * per_step,
           t.discriminator_update_s * per_step,
           t.total_s() * per_step};
    return 1e3 / ms->total;
  };
  TrainBenchmark r;
  r.batch = options.batch;
  r.steps_per_s_1_thread = time(1, &r.one_thread);
  r.steps_per_s_2_threads = time(2, &r.two_threads);
  return r;
}

ReconstructBenchmark RunReconstructBenchmark(const ReconstructBenchmarkOptions& o) {
  RequireInput(o.patches >= 1, "--patches", "expected at least 1");
  RequireInput(o.batch >= 1, "--batch", "expected at least 1");
  const models::ModelSidecar sidecar =
      config::LoadModelSidecar(o.model, models::ModelKind::kReconstruction);
  const models::ReconstructionModel model = models::ReconstructionModel::Load(o.model, sidecar);
  const BenchPatches patches = RandomPatches(o.patches, model.patch_size());
  // Seconds of one pass of Reconstruct over all the patches, `batch` at a time.
  const auto pass = [&](int batch) {
    return SecondsOf(
        [&] { model.Reconstruct(patches.radar, patches.trajectory, patches.radar_hits, batch); });
  };
  const double n = o.patches;
  ReconstructBenchmark r;
  r.patch_px = model.patch_size();
  models::ReconstructionModel::SetThreads(1);
  pass(1);
  r.ms_per_patch_1_thread = pass(1) / n * 1e3;
  pass(o.batch);
  r.ms_per_patch_batched_1_thread = pass(o.batch) / n * 1e3;
  models::ReconstructionModel::SetThreads(2);
  pass(o.batch);
  r.patches_per_s_2_threads = n / pass(o.batch);
  return r;
}

ClassifyBenchmark RunClassifyBenchmark(const ClassifyBenchmarkOptions& o) {
  RequireInput(o.sois >= 1, "--sois", "expected at least 1");
  RequireInput(o.batch >= 1, "--batch", "expected at least 1");
  const models::SurfaceModel model = models::SurfaceModel::Load(o.model);
  models::SetClassifierThreads(1);
  const models::FeatureMatrix x = RandomSois(model.info(), o.sois);
  MicrosecondsPerSoi(model, x, o.batch);  // warm-up
  ClassifyBenchmark r;
  r.classifier = models::ToString(model.info().kind);
  r.soi_width = x.cols;
  r.us_per_soi_single = MicrosecondsPerSoi(model, x, 1);
  r.us_per_soi_batched = MicrosecondsPerSoi(model, x, o.batch);
  return r;
}

UpsampleBenchmark RunUpsampleBenchmark(const UpsampleBenchmarkOptions& o) {
  RequireInput(o.frames >= 1, "--frames", "expected at least 1");
  const models::ModelSidecar sidecar =
      config::LoadModelSidecar(o.model, models::ModelKind::kUpsampler);
  const models::UpsamplerModel model = models::UpsamplerModel::Load(o.model, sidecar);
  models::UpsamplerModel::SetThreads(1);
  const std::vector<cv::Mat> frames = RandomFrames(model.history());
  for (int k = 0; k < 3; ++k) model.Upsample(frames);
  std::vector<double> ms;
  for (int k = 0; k < o.frames; ++k) {
    ms.push_back(1e3 * SecondsOf([&] { model.Upsample(frames); }));
  }
  UpsampleBenchmark r;
  r.history = model.history();
  for (double v : ms) r.ms_per_frame_mean_1_thread += v / ms.size();
  std::nth_element(ms.begin(), ms.begin() + ms.size() / 2, ms.end());
  r.ms_per_frame_median_1_thread = ms[ms.size() / 2];
  return r;
}

}  // namespace millimap::experiments
