// The model benchmarks (tools/experiments/model_benchmarks.h), each run for a few inputs on the
// shipped models (the smallest there are to hand, and the benchmarks' defaults): the figures
// are there and positive, and bad counts name their flag. No timed assertion.

#include "tools/experiments/model_benchmarks.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/support/input_error.h"

namespace millimap::experiments {
namespace {

const std::string kPretrained = std::string(MILLIMAP_SOURCE_DIR) + "/models/pretrained";

void ExpectPositive(const std::vector<double>& figures) {
  for (size_t i = 0; i < figures.size(); ++i) EXPECT_GT(figures[i], 0) << "figure " << i;
}

TEST(RunReconstructBenchmark, GivesPositiveFiguresForAFewPatches) {
  const ReconstructBenchmark r = RunReconstructBenchmark({kPretrained + "/reconstruction", 2, 2});
  EXPECT_EQ(r.patch_px, 64);
  ExpectPositive(
      {r.ms_per_patch_1_thread, r.ms_per_patch_batched_1_thread, r.patches_per_s_2_threads});
}

TEST(RunTrainBenchmark, TimesEveryStageOfTheDefaultConfigsStep) {
  const std::string config = std::string(MILLIMAP_SOURCE_DIR) + "/configs/train/default.yaml";
  const TrainBenchmark r = RunTrainBenchmark({config, 16, 0, 1});
  EXPECT_EQ(r.batch, 16);
  for (const TrainStageMs& ms : {r.one_thread, r.two_threads}) {
    // Every term of the default losses runs, so every stage takes time; the total is their sum.
    ExpectPositive({ms.batch, ms.generator, ms.gan, ms.perceptual, ms.prior, ms.generator_update,
                    ms.discriminator_update});
    EXPECT_NEAR(ms.total,
                ms.batch + ms.generator + ms.gan + ms.perceptual + ms.prior + ms.generator_update +
                    ms.discriminator_update,
                1e-9 * ms.total);
  }
  EXPECT_NEAR(r.steps_per_s_1_thread, 1e3 / r.one_thread.total, 1e-9 * r.steps_per_s_1_thread);
}

TEST(RunClassifyBenchmark, GivesPositiveFiguresForAFewSois) {
  // 40 SOIs in batches of 7: the last call takes the 5 left over.
  const ClassifyBenchmark r = RunClassifyBenchmark({kPretrained + "/surface_cnn", 40, 7});
  EXPECT_EQ(r.classifier, "cnn");
  EXPECT_GT(r.soi_width, 0);
  ExpectPositive({r.us_per_soi_single, r.us_per_soi_batched});
}

TEST(RunUpsampleBenchmark, GivesPositiveFiguresForAFewFrames) {
  const UpsampleBenchmark r = RunUpsampleBenchmark({kPretrained + "/upsampler", 2});
  EXPECT_GE(r.history, 0);
  ExpectPositive({r.ms_per_frame_median_1_thread, r.ms_per_frame_mean_1_thread});
}

TEST(ModelBenchmarks, NameTheFlagOfACountBelowOne) {
  using testing::InputErrorOf;
  const std::string model = kPretrained + "/reconstruction";
  EXPECT_NE(InputErrorOf([&] {
              RunReconstructBenchmark({model, 0, 2});
            }).find("--patches"),
            std::string::npos);
  EXPECT_NE(InputErrorOf([&] {
              RunReconstructBenchmark({model, 3, 0});
            }).find("--batch"),
            std::string::npos);
  const std::string config = std::string(MILLIMAP_SOURCE_DIR) + "/configs/train/default.yaml";
  EXPECT_NE(InputErrorOf([&] {
              RunTrainBenchmark({config, 16, 0, 0});
            }).find("--steps"),
            std::string::npos);
  EXPECT_NE(InputErrorOf([&] {
              RunTrainBenchmark({config, 15, 0, 1});  // fewer pairs than the batch of 16
            }).find("--pairs"),
            std::string::npos);
  EXPECT_NE(InputErrorOf([&] {
              RunClassifyBenchmark({model, 0, 2});
            }).find("--sois"),
            std::string::npos);
  EXPECT_NE(InputErrorOf([&] {
              RunUpsampleBenchmark({model, 0});
            }).find("--frames"),
            std::string::npos);
}

}  // namespace
}  // namespace millimap::experiments
