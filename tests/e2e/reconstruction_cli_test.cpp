// End to end: `millimap train`, `train-features`, `reconstruct`, `bench reconstruct`, `bench
// train` and `experiment reconstruction --quick` through the command line; one-line errors with
// exit 2 for a model of another architecture, truncated weights, a directory without its sidecar
// and a dataset whose pairs do not match; and the shipped model beating the raw radar grid on a
// small simulated run.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "sim/core/atomic_file.h"
#include "sim/core/ros_map_io.h"
#include "tests/e2e/cli_runner.h"
#include "tests/mapping/dataset/synthetic_run.h"
#include "tests/support/test_folder.h"
#include "tools/fixtures/box_room.h"

namespace millimap {
namespace {
namespace fs = std::filesystem;

// A training config small enough for seconds of training.
constexpr const char* kTinyConfig =
    "batch: 4\nepochs: 1\ndecay_epochs: 1\nthreads: 1\nvalidation_patches: 4\n"
    "generator: {ngf: 4, blocks: 1}\ndiscriminator: {ndf: 4}\n"
    "loss: {perceptual: 0}\n";

class ReconstructionCli : public ::testing::Test {
 protected:
  void SetUp() override { root_ = testing::TestFolder(); }
  std::string Path(const std::string& name) const { return (root_ / name).string(); }

  // A synthetic box-room run, its training set and a tiny model trained on it.
  void TrainTinyModel() {
    run_ = Path("run_a");
    mapping::testing::WriteSyntheticRun(run_);
    SaveRosMap(Path("truth.yaml"),
               fixtures::BoxRoomRaster(mapping::testing::SyntheticRunOptions().room, 0.1), "png");
    ASSERT_EQ(testing::RunMillimap("-q dataset --runs " + run_ + " --truth " + Path("truth.yaml") +
                                   " --augment 3 --out " + Path("ds"))
                  .exit_code,
              0);
    WriteFileAtomic(Path("tiny.yaml"), kTinyConfig);
    const testing::CliResult r = testing::RunMillimap(
        "-q train --data " + Path("ds") + " --config " + Path("tiny.yaml") + " --out " +
        Path("model"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }

  fs::path root_;
  std::string run_;
};

TEST_F(ReconstructionCli, TrainReconstructAndBench) {
  TrainTinyModel();
  EXPECT_TRUE(fs::is_regular_file(Path("model/model.yaml")));
  EXPECT_TRUE(fs::is_regular_file(Path("model/generator.pt")));
  testing::CliResult r = testing::RunMillimap("-q reconstruct --run " + run_ + " --model " +
                                              Path("model") + " --out " + Path("rec/map.yaml"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const RosMap map = LoadRosMap(Path("rec/map.yaml"));
  EXPECT_TRUE(fs::is_regular_file(Path("rec/map.png")));
  EXPECT_NEAR(map.resolution, 0.1, 1e-12);
  r = testing::RunMillimap("evaluate --map " + Path("rec/map.yaml") + " --truth " +
                           Path("truth.yaml") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(testing::LastJsonObject(r.output).contains("l1_dm"));
  r = testing::RunMillimap("bench reconstruct --model " + Path("model") + " --patches 4 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Json bench = testing::LastJsonObject(r.output);
  EXPECT_GT(bench.value("ms_per_patch_1_thread", 0.0), 0.0) << r.output;
  EXPECT_GT(bench.value("patches_per_s_2_threads", 0.0), 0.0) << r.output;
  r = testing::RunMillimap("bench train --pairs 16 --warmup 0 --steps 1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_GT(testing::LastJsonObject(r.output).value("steps_per_s_2_threads", 0.0), 0.0) << r.output;
  // Resuming a finished training does nothing more and succeeds.
  r = testing::RunMillimap("-q train --data " + Path("ds") + " --out " + Path("model") +
                           " --resume");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST_F(ReconstructionCli, BadModelsAndDatasetsExitTwoWithOneLine) {
  TrainTinyModel();
  const auto expect_bad = [](const testing::CliResult& r, const std::string& needle) {
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(needle), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("libtorch"), std::string::npos) << r.output;
    EXPECT_LE(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  };
  const std::string reconstruct = "-q reconstruct --run " + run_ + " --out " + Path("o.yaml") +
                                  " --model ";
  // A sidecar that states another architecture than the weights have.
  fs::copy(Path("model"), Path("other"), fs::copy_options::recursive);
  std::ifstream in(Path("other/model.yaml"));
  std::string yaml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  yaml.replace(yaml.find("ngf: 4"), 6, "ngf: 8");
  WriteFileAtomic(Path("other/model.yaml"), yaml);
  expect_bad(testing::RunMillimap(reconstruct + Path("other")), "architecture");
  // Truncated weights.
  fs::copy(Path("model"), Path("cut"), fs::copy_options::recursive);
  fs::resize_file(Path("cut/generator.pt"), fs::file_size(Path("cut/generator.pt")) / 3);
  expect_bad(testing::RunMillimap(reconstruct + Path("cut")), "generator.pt");
  // Weights without their sidecar.
  fs::copy(Path("model"), Path("bare"), fs::copy_options::recursive);
  fs::remove(Path("bare/model.yaml"));
  expect_bad(testing::RunMillimap(reconstruct + Path("bare")), "no sidecar");
  // A dataset whose input has lost its target.
  fs::copy(Path("ds"), Path("ds_bad"), fs::copy_options::recursive);
  const fs::path first = *fs::directory_iterator(Path("ds_bad/train_B"));
  fs::remove(first);
  expect_bad(testing::RunMillimap("-q train --data " + Path("ds_bad") + " --config " +
                                  Path("tiny.yaml") + " --out " + Path("m2")),
             "has no target image");
  // Resuming a folder that holds no model.
  expect_bad(testing::RunMillimap("-q train --data " + Path("ds") + " --out " + Path("none") +
                                  " --resume"),
             "none: nothing to resume: no model.yaml");
}

TEST_F(ReconstructionCli, FeatureNetworkTrainsAndFeedsThePerceptualLoss) {
  TrainTinyModel();
  WriteFileAtomic(Path("features.yaml"), "batch: 8\nepochs: 1\nthreads: 1\n");
  testing::CliResult r = testing::RunMillimap("-q train-features --data " + Path("ds") +
                                              " --config " + Path("features.yaml") + " --out " +
                                              Path("features"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::is_regular_file(Path("features/features.pt")));
  WriteFileAtomic(Path("on.yaml"),
                  "batch: 4\nepochs: 1\ndecay_epochs: 0\nthreads: 1\nmax_steps: 2\n"
                  "generator: {ngf: 4, blocks: 1}\ndiscriminator: {ndf: 4}\n"
                  "loss: {perceptual: 10, feature_network: features}\n");
  r = testing::RunMillimap("-q train --data " + Path("ds") + " --config " + Path("on.yaml") +
                           " --out " + Path("p2"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // A feature network that is not there is one line, exit 2.
  WriteFileAtomic(Path("missing.yaml"),
                  "loss: {perceptual: 10, feature_network: no_such_features}\n");
  r = testing::RunMillimap("-q train --data " + Path("ds") + " --config " + Path("missing.yaml") +
                           " --out " + Path("p3"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no_such_features"), std::string::npos) << r.output;
}

TEST_F(ReconstructionCli, ExperimentQuickWritesTheTables) {
  const testing::CliResult r =
      testing::RunMillimap("-q experiment reconstruction --quick --out " + Path("exp"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream md(Path("exp/reconstruction.md"));
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  for (const char* row : {"raw radar grid", "line fitting", "pix2pix", "cGAN without prior",
                          "| ours |", "edge prior", "K = 1", "K = 3", "trained on the truth"}) {
    EXPECT_NE(text.find(row), std::string::npos) << row;
  }
  EXPECT_NE(text.find("cross-floor"), std::string::npos);
  EXPECT_NE(text.find("cross-building"), std::string::npos);
  EXPECT_TRUE(fs::is_regular_file(Path("exp/reconstruction.csv")));
}

// The shipped model on a run it never saw: a generated office floor of another seed than its
// training buildings, 40 s of robot route.
TEST_F(ReconstructionCli, ShippedModelBeatsTheRawRadarGridOnASimulatedRun) {
  // `reconstruct` without --model uses the shipped model; this branch does not ship one yet.
  if (!fs::is_regular_file(std::string(MILLIMAP_SOURCE_DIR) +
                           "/models/pretrained/reconstruction/model.yaml")) {
    GTEST_SKIP() << "no shipped model in models/pretrained/reconstruction";
  }
  ASSERT_EQ(testing::RunMillimap("-q scene generate --style office --floors 1 --seed 77 --out " +
                                 Path("b")).exit_code, 0);
  testing::CliResult r = testing::RunMillimap("-q simulate --scene " + Path("b/floor_0.yaml") +
                                              " --seed 3 --duration 40 --out " + Path("run"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = testing::RunMillimap("-q reconstruct --run " + Path("run") + " --out " + Path("rec.yaml") +
                           " --radar-out " + Path("radar.yaml"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = testing::RunMillimap("-q map --run " + Path("run") + " --sensor lidar --out " +
                           Path("lidar.yaml"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto iou = [this](const std::string& map) {
    const testing::CliResult e = testing::RunMillimap(
        "evaluate --map " + Path(map) + " --truth " + Path("lidar.yaml") + " --json");
    return testing::LastJsonObject(e.output).value("iou_occupied", -1.0);
  };
  const double reconstructed = iou("rec.yaml"), radar = iou("radar.yaml");
  EXPECT_GT(reconstructed, radar) << "reconstructed " << reconstructed << ", radar " << radar;
}

}  // namespace
}  // namespace millimap
