#include "tools/config/train_config.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "sim/core/atomic_file.h"
#include "sim/core/error.h"
#include "tests/support/test_folder.h"

namespace millimap::config {
namespace {
namespace fs = std::filesystem;

std::string ErrorOf(const std::string& yaml) {
  try {
    ParseTrainOptions(ConfigNode::FromString(yaml, "t.yaml"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// configs/train/shipped.yaml is what the shipped model's sidecar says it was trained with, but
// for the feature network's path (the sidecar records the one training read).
TEST(TrainConfig, ShippedConfigIsTheShippedModelsTraining) {
  const std::string source = MILLIMAP_SOURCE_DIR;
  models::TrainOptions config = LoadTrainConfig(source + "/configs/train/shipped.yaml");
  models::TrainOptions trained =
      LoadModelSidecar(source + "/models/pretrained/reconstruction",
                       models::ModelKind::kReconstruction)
          .options;
  EXPECT_DOUBLE_EQ(config.loss.l1, 100);
  config.loss.feature_network = trained.loss.feature_network = "";
  EXPECT_EQ(models::TrainConfigYaml(config, 0), models::TrainConfigYaml(trained, 0));
  EXPECT_EQ(config.generator.ngf, trained.generator.ngf);
  EXPECT_EQ(config.generator.blocks, trained.generator.blocks);
  EXPECT_EQ(config.generator.downsamplings, trained.generator.downsamplings);
  EXPECT_EQ(config.discriminator.ndf, trained.discriminator.ndf);
}

TEST(TrainConfig, BundledDefaultIsMilliMapsLossesOnASmallNetwork) {
  const models::TrainOptions o =
      LoadTrainConfig(std::string(MILLIMAP_SOURCE_DIR) + "/configs/train/default.yaml");
  EXPECT_EQ(o.target, models::TrainTarget::kLidar);
  EXPECT_EQ(o.batch, 16);
  EXPECT_DOUBLE_EQ(o.learning_rate, 2e-4);
  EXPECT_DOUBLE_EQ(o.beta1, 0.5);
  EXPECT_EQ(o.discriminator.scales, 2);
  EXPECT_DOUBLE_EQ(o.loss.feature_matching, 10);
  EXPECT_DOUBLE_EQ(o.loss.perceptual, 10);
  EXPECT_DOUBLE_EQ(o.loss.prior, 5);
  EXPECT_EQ(o.loss.prior_kernels, models::PriorKernels::kLine);
  // Resolved against the config's folder.
  EXPECT_EQ(
      o.loss.feature_network,
      (fs::path(MILLIMAP_SOURCE_DIR) / "models/pretrained/features").lexically_normal().string());
  const models::FeatureTrainOptions f =
      LoadFeatureTrainConfig(std::string(MILLIMAP_SOURCE_DIR) + "/configs/train/features.yaml");
  EXPECT_DOUBLE_EQ(f.drop_fraction, 0.5);
}

TEST(TrainConfig, ErrorsNameFileLineAndKey) {
  std::string e = ErrorOf("batch: 4\nloss:\n  gan: 1\n  prior: -2\n  perceptual: 0\n");
  EXPECT_NE(e.find("t.yaml:4"), std::string::npos) << e;
  EXPECT_NE(e.find("loss.prior"), std::string::npos) << e;
  e = ErrorOf("generator: {kind: vgg}\n");
  EXPECT_NE(e.find("expected 'global' or 'unet'"), std::string::npos) << e;
  e = ErrorOf("generator: {downsamplings: 4, patch_size: 40}\nloss: {perceptual: 0}\n");
  EXPECT_NE(e.find("generator.patch_size"), std::string::npos) << e;
  e = ErrorOf("epoch: 3\n");  // a typo
  EXPECT_NE(e.find("epoch"), std::string::npos) << e;
  e = ErrorOf("loss: {perceptual: 10, feature_network: ''}\n");
  EXPECT_NE(e.find("loss.feature_network"), std::string::npos) << e;
}

TEST(ModelSidecar, RoundTripsThroughItsYaml) {
  const fs::path dir = ::millimap::testing::TestFolder();
  models::ModelSidecar s;
  s.code_version = "0.1.0 abc";
  s.torch_version = "1.13.1";
  s.world_size = 2;
  s.dataset = {"some \"ds\"", 100, 12, "0123456789abcdef"};
  s.options.generator.ngf = 12;
  s.options.generator.kind = models::GeneratorKind::kUNet;
  s.options.generator.downsamplings = 6;
  s.options.discriminator.scales = 3;
  s.options.loss.prior_kernels = models::PriorKernels::kEdge;
  s.options.loss.feature_network = "features";
  s.options.target = models::TrainTarget::kTruth;
  s.options.learning_rate = 1.0 / 3.0;
  s.options.seed = 99;
  s.progress = {2, 40, 60, 12.5, false};
  s.metrics = {{1, 20, 3.5, 0.25, 0.4, 0.35, 6.0}, {2, 40, 3.0, 0.2, 0.45, 0.4, 12.5}};
  WriteFileAtomic((dir / "model.yaml").string(), models::SidecarYaml(s));
  const models::ModelSidecar r = LoadModelSidecar(dir.string(), models::ModelKind::kReconstruction);
  EXPECT_EQ(r.code_version, s.code_version);
  EXPECT_EQ(r.world_size, 2);
  EXPECT_EQ(r.dataset.path, s.dataset.path);
  EXPECT_EQ(r.dataset.manifest_fnv1a, s.dataset.manifest_fnv1a);
  EXPECT_EQ(r.options.generator.kind, models::GeneratorKind::kUNet);
  EXPECT_EQ(r.options.generator.ngf, 12);
  EXPECT_EQ(r.options.discriminator.scales, 3);
  EXPECT_EQ(r.options.loss.prior_kernels, models::PriorKernels::kEdge);
  EXPECT_EQ(r.options.target, models::TrainTarget::kTruth);
  EXPECT_EQ(r.options.learning_rate, 1.0 / 3.0);  // bit for bit
  EXPECT_EQ(r.seed(), 99u);
  EXPECT_EQ(r.progress.step, 40);
  ASSERT_EQ(r.metrics.size(), 2u);
  EXPECT_DOUBLE_EQ(r.metrics[1].val_patch_iou, 0.4);
  EXPECT_EQ(models::SidecarYaml(r), models::SidecarYaml(s));
  // The wrong kind, and a directory without its sidecar, are input errors.
  EXPECT_THROW(LoadModelSidecar(dir.string(), models::ModelKind::kFeatures), InputError);
  fs::remove(dir / "model.yaml");
  EXPECT_THROW(LoadModelSidecar(dir.string(), models::ModelKind::kReconstruction), InputError);
}

}  // namespace
}  // namespace millimap::config
