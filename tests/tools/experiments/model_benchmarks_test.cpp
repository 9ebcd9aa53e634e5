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
