// Training on a tiny hand-drawn set (tiny_dataset.h): a few steps lower the reconstruction
// loss, the checkpoint round trip, resuming equal to not stopping, the sidecar, and bad
// weights and datasets.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "models/map_prior_loss.h"
#include "models/reconstruction/checkpoint.h"
#include "models/reconstruction/generator.h"
#include "models/reconstruction/patch_dataset.h"
#include "models/reconstruction/training.h"
#include "sim/core/error.h"
#include "sim/core/image_io.h"
#include "tests/support/test_folder.h"
#include "tiny_dataset.h"
#include "tools/config/train_config.h"

namespace millimap::models {
namespace {
namespace fs = std::filesystem;

TrainOptions TinyOptions() {
  TrainOptions o;
  o.generator.ngf = 4;
  o.generator.blocks = 1;
  o.discriminator.ndf = 4;
  o.loss.perceptual = 0;
  o.batch = 4;
  o.epochs = 2;
  o.decay_epochs = 1;
  o.threads = 1;
  o.validation_patches = 4;
  return o;
}

TrainRun RunOn(const std::string& data, const std::string& out) {
  TrainRun run;
  run.dataset_dir = data;
  run.out_dir = out;
  run.code_version = "test";
  return run;
}

std::shared_ptr<Generator> Trained(const std::string& dir, const GeneratorOptions& options) {
  auto g = MakeGenerator(options);
  LoadModule(*g, dir + "/" + kGeneratorFile, "generator");
  return g;
}

// The reconstruction part of the loss (prior and L1) of `g`, of `channels` input planes, on all
// train pairs.
double ReconstructionLoss(Generator& g, int channels, const PatchDataset& data) {
  torch::NoGradGuard no_grad;
  std::vector<int64_t> all;
  for (int64_t i = 0; i < data.train.size(); ++i) all.push_back(i);
  const torch::Tensor out = g.forward(InputBatch(data.train, all, channels));
  const torch::Tensor target = TargetBatch(data.train, all, false);
  return (MapPriorLoss(out, target) + torch::l1_loss(out, target)).item<double>();
}

// With the radar map and trajectory as input, and with the radar's hits as a third plane.
class TrainingInputs : public ::testing::TestWithParam<int> {};

TEST_P(TrainingInputs, AFewStepsOnATinySetLowerTheLoss) {
  const std::string dir = ::millimap::testing::TestFolder();
  tiny::WriteTinyDataset(dir + "/ds");
  TrainOptions o = TinyOptions();
  o.learning_rate = 2e-3;
  o.epochs = 4;
  o.generator.input_channels = GetParam();
  const PatchDataset data = LoadPatchDataset(dir + "/ds", 64, false, 1);
  torch::manual_seed(o.seed);  // the trainer's initial generator
  const auto initial = MakeGenerator(o.generator);
  const ModelSidecar done = TrainReconstruction(o, RunOn(dir + "/ds", dir + "/model"));
  EXPECT_TRUE(done.progress.finished);
  EXPECT_EQ(done.progress.step, done.progress.total_steps);
  const auto trained = Trained(dir + "/model", o.generator);
  const int channels = o.generator.input_channels;
  EXPECT_LT(ReconstructionLoss(*trained, channels, data),
            0.8 * ReconstructionLoss(*initial, channels, data));
  ASSERT_EQ(done.metrics.size(), 5u);  // one line per epoch
  EXPECT_LT(done.metrics.back().loss_g, done.metrics.front().loss_g);
}

INSTANTIATE_TEST_SUITE_P(Channels, TrainingInputs, ::testing::Values(2, 3));

TEST(Training, CheckpointRoundTripGivesIdenticalOutputs) {
  const std::string dir = ::millimap::testing::TestFolder();
  GeneratorOptions o;
  o.ngf = 4;
  torch::manual_seed(5);
  const auto a = MakeGenerator(o);
  SaveModule(*a, dir + "/g.pt");
  torch::manual_seed(6);
  const auto b = MakeGenerator(o);
  const torch::Tensor input = torch::rand({3, 2, 64, 64});
  EXPECT_FALSE(torch::equal(a->forward(input), b->forward(input)));
  LoadModule(*b, dir + "/g.pt", "generator");
  EXPECT_TRUE(torch::equal(a->forward(input), b->forward(input)));
}

TEST(Training, ResumingEqualsNotStopping) {
  const std::string dir = ::millimap::testing::TestFolder();
  tiny::WriteTinyDataset(dir + "/ds");
  const TrainOptions o = TinyOptions();
  TrainReconstruction(o, RunOn(dir + "/ds", dir + "/straight"));
  TrainOptions first = o;
  first.max_steps = 5;  // stops inside the second epoch
  const ModelSidecar stopped = TrainReconstruction(first, RunOn(dir + "/ds", dir + "/resumed"));
  EXPECT_FALSE(stopped.progress.finished);
  EXPECT_EQ(stopped.progress.step, 5);
  const ModelSidecar sidecar =
      config::LoadModelSidecar(dir + "/resumed", ModelKind::kReconstruction);
  EXPECT_EQ(sidecar.progress.step, 5);
  TrainOptions rest = sidecar.options;
  rest.max_steps = 0;
  TrainRun run = RunOn(dir + "/ds", dir + "/resumed");
  run.resume = &sidecar;
  EXPECT_TRUE(TrainReconstruction(rest, run).progress.finished);
  const auto straight = Trained(dir + "/straight", o.generator);
  const auto resumed = Trained(dir + "/resumed", o.generator);
  const auto p = straight->parameters(), q = resumed->parameters();
  ASSERT_EQ(p.size(), q.size());
  for (size_t i = 0; i < p.size(); ++i) EXPECT_TRUE(torch::equal(p[i], q[i])) << "parameter " << i;
}

TEST(Training, SidecarDescribesTheRun) {
  const std::string dir = ::millimap::testing::TestFolder();
  tiny::WriteTinyDataset(dir + "/ds");
  TrainOptions o = TinyOptions();
  o.seed = 42;
  o.loss.prior_kernels = PriorKernels::kEdge;
  TrainReconstruction(o, RunOn(dir + "/ds", dir + "/model"));
  const ModelSidecar s = config::LoadModelSidecar(dir + "/model", ModelKind::kReconstruction);
  EXPECT_EQ(s.seed(), 42u);
  EXPECT_EQ(s.code_version, "test");
  EXPECT_EQ(s.torch_version, TORCH_VERSION);
  EXPECT_EQ(s.options.generator.ngf, 4);
  EXPECT_EQ(s.options.loss.prior_kernels, PriorKernels::kEdge);
  EXPECT_EQ(s.dataset.path, dir + "/ds");
  EXPECT_GT(s.dataset.train_pairs, 0);
  EXPECT_EQ(s.dataset.manifest_fnv1a.size(), 16u);
  EXPECT_EQ(s.metrics.size(), 3u);
  EXPECT_TRUE(s.progress.finished);
  EXPECT_TRUE(fs::is_regular_file(dir + "/model/" + kTrainingStateFile));
}

TEST(Checkpoint, WeightsOfAnotherArchitectureAreAnInputError) {
  const std::string dir = ::millimap::testing::TestFolder();
  GeneratorOptions small;
  small.ngf = 4;
  SaveModule(*MakeGenerator(small), dir + "/g.pt");
  GeneratorOptions wide = small;
  wide.ngf = 8;
  try {
    LoadModule(*MakeGenerator(wide), dir + "/g.pt", "generator");
    FAIL() << "loaded weights of another width";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not generator weights of this architecture"),
              std::string::npos)
        << e.what();
  }
  GeneratorOptions deeper = small;
  deeper.blocks = 6;  // parameters the file does not hold
  EXPECT_THROW(LoadModule(*MakeGenerator(deeper), dir + "/g.pt", "generator"), InputError);
}

TEST(Checkpoint, TruncatedOrMissingWeightsAreAnInputError) {
  const std::string dir = ::millimap::testing::TestFolder();
  GeneratorOptions o;
  o.ngf = 4;
  SaveModule(*MakeGenerator(o), dir + "/g.pt");
  const auto size = fs::file_size(dir + "/g.pt");
  fs::resize_file(dir + "/g.pt", size / 2);
  EXPECT_THROW(LoadModule(*MakeGenerator(o), dir + "/g.pt", "generator"), InputError);
  EXPECT_THROW(LoadModule(*MakeGenerator(o), dir + "/none.pt", "generator"), InputError);
}

TEST(Checkpoint, ModelDirectoryWithoutSidecarIsAnInputError) {
  const std::string dir = ::millimap::testing::TestFolder();
  GeneratorOptions o;
  o.ngf = 4;
  SaveModule(*MakeGenerator(o), dir + "/" + kGeneratorFile);
  try {
    config::LoadModelSidecar(dir, ModelKind::kReconstruction);
    FAIL() << "loaded a model directory without model.yaml";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no sidecar model.yaml"), std::string::npos) << e.what();
  }
}

TEST(PatchDataset, MismatchedPairsAndSizesAreInputErrors) {
  const std::string dir = ::millimap::testing::TestFolder();
  tiny::WriteTinyDataset(dir + "/ds");
  const PatchDataset good = LoadPatchDataset(dir + "/ds", 64, true, 1);
  ASSERT_GT(good.train.size(), 0);
  const std::string name = good.train.files[0];
  // A target without its input.
  fs::copy(dir + "/ds", dir + "/orphan", fs::copy_options::recursive);
  fs::rename(dir + "/orphan/train_A/" + name, dir + "/orphan/train_A/moved.png.bak");
  EXPECT_THROW(LoadPatchDataset(dir + "/orphan", 64, false, 1), InputError);
  // A target of another size.
  fs::copy(dir + "/ds", dir + "/size", fs::copy_options::recursive);
  WriteImage(dir + "/size/train_B/" + name, cv::Mat(32, 32, CV_8UC1, cv::Scalar(254)));
  try {
    LoadPatchDataset(dir + "/size", 64, false, 1);
    FAIL() << "loaded a 32 px target";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expected 64 x 64 px, got 32 x 32"), std::string::npos)
        << e.what();
  }
  // An input that is not RGB.
  fs::copy(dir + "/ds", dir + "/grey", fs::copy_options::recursive);
  WriteImage(dir + "/grey/train_A/" + name, cv::Mat(64, 64, CV_8UC1, cv::Scalar(254)));
  EXPECT_THROW(LoadPatchDataset(dir + "/grey", 64, false, 1), InputError);
  // No manifest: not a complete dataset.
  fs::remove(dir + "/ds/manifest.csv");
  EXPECT_THROW(LoadPatchDataset(dir + "/ds", 64, false, 1), InputError);
}

TEST(PatchDataset, EncodesTheInputChannelsAsTheAImageHoldsThem) {
  const std::string dir = ::millimap::testing::TestFolder();
  tiny::WriteTinyDataset(dir + "/ds");
  const PatchDataset data = LoadPatchDataset(dir + "/ds", 64, true, 2);
  const cv::Mat a = ReadImage(dir + "/ds/train_A/" + data.train.files[0]);
  const torch::Tensor input = data.train.input[0];
  EXPECT_EQ(input[0][5][7].item<uint8_t>(), a.at<cv::Vec3b>(5, 7)[2]);   // R: radar
  EXPECT_EQ(input[1][48][30].item<uint8_t>(), a.at<cv::Vec3b>(48, 30)[1]);  // G: trajectory
  ASSERT_EQ(input.size(0), 3);
  cv::Mat hits;
  cv::extractChannel(a, hits, 0);  // B: radar hits
  EXPECT_TRUE(torch::equal(input[2], torch::from_blob(hits.data, {64, 64}, torch::kUInt8)));
  EXPECT_GT(input[2].count_nonzero().item<int64_t>(), 0);
  const torch::Tensor encoded = InputBatch(data.train, {0}, 2);
  ASSERT_EQ(encoded.size(1), 2);
  EXPECT_FLOAT_EQ(encoded[0][0][5][7].item<float>(), a.at<cv::Vec3b>(5, 7)[2] / 127.5f - 1.f);
  EXPECT_EQ(InputBatch(data.train, {0}, 3).size(1), 3);
  EXPECT_THROW(InputBatch(data.train, {0}, 4), InputError);
}

}  // namespace
}  // namespace millimap::models
