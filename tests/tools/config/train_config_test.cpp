#include "tools/config/train_config.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "models/options/train_option_fields.h"
#include "sim/core/atomic_file.h"
#include "sim/core/error.h"
#include "sim/core/field_table_text.h"
#include "tests/support/input_error.h"
#include "tests/support/test_folder.h"

namespace millimap::config {
namespace {
namespace fs = std::filesystem;

std::string ErrorOf(const std::string& yaml) {
  return testing::InputErrorOf([&] { ParseTrainOptions(ConfigNode::FromString(yaml, "t.yaml")); });
}

// configs/train/shipped.yaml is what the shipped model's sidecar says it was trained with, but
// for the feature network's path (the sidecar records the one training read).
TEST(TrainConfig, ShippedConfigIsTheShippedModelsTraining) {
  const std::string source = MILLIMAP_SOURCE_DIR;
  models::TrainOptions config = LoadTrainConfig(source + "/configs/train/shipped.yaml");
  models::TrainOptions trained = LoadModelSidecar(source + "/models/pretrained/reconstruction",
                                                  models::ModelKind::kReconstruction)
                                     .options;
  EXPECT_DOUBLE_EQ(config.loss.l1, 100);
  config.loss.feature_network = trained.loss.feature_network = "";
  EXPECT_EQ(models::TrainConfigYaml(config, 0), models::TrainConfigYaml(trained, 0));
  EXPECT_EQ(config.generator.ngf, trained.generator.ngf);
  EXPECT_EQ(config.generator.input_channels, trained.generator.input_channels);
  EXPECT_EQ(config.generator.input_skip, trained.generator.input_skip);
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
  EXPECT_NE(e.find("t.yaml:1"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown generator kind 'vgg'; expected global or unet"), std::string::npos)
      << e;
  e = ErrorOf("generator: {downsamplings: 4, patch_size: 40}\nloss: {perceptual: 0}\n");
  EXPECT_NE(e.find("generator.patch_size"), std::string::npos) << e;
  e = ErrorOf("epoch: 3\n");  // a typo
  EXPECT_NE(e.find("epoch"), std::string::npos) << e;
  e = ErrorOf("loss: {perceptual: 10, feature_network: ''}\n");
  EXPECT_NE(e.find("loss.feature_network"), std::string::npos) << e;
  // A rule of the table: the key's line and the rule's text.
  e = ErrorOf("batch: 4\ndiscriminator:\n  scales: 9\n");
  EXPECT_NE(e.find("t.yaml:3: key 'discriminator.scales': must be in [1, 4]"), std::string::npos)
      << e;
  e = ErrorOf("beta2: 1\n");
  EXPECT_NE(e.find("t.yaml:1: key 'beta2': must be in [0, 1)"), std::string::npos) << e;
}

// Every key a config file has is read, and written back as it was read: the table's writer and
// reader agree on every key, the upsampler's loss group and network word included.
TEST(TrainConfig, EachTableWritesWhatItReads) {
  models::TrainOptions o;
  o.generator.kind = models::GeneratorKind::kUNet;
  o.generator.blocks = 0;
  o.discriminator.ndf = 8;
  o.loss.prior_kernels = models::PriorKernels::kEdge;
  o.loss.feature_network = "/abs/features";
  o.learning_rate = 1.0 / 3.0;
  o.seed = 18446744073709551615u;  // the largest seed
  o.target = models::TrainTarget::kTruth;
  std::ostringstream text;
  WriteFields(text, models::TrainOptionsFields(), o);
  const models::TrainOptions r = ParseTrainOptions(ConfigNode::FromString(text.str(), "o.yaml"));
  std::ostringstream again;
  WriteFields(again, models::TrainOptionsFields(), r);
  EXPECT_EQ(again.str(), text.str());
  EXPECT_EQ(r.learning_rate, 1.0 / 3.0);  // bit for bit
  EXPECT_EQ(r.seed, o.seed);
  EXPECT_EQ(r.generator.kind, models::GeneratorKind::kUNet);
  EXPECT_NE(text.str().find("  prior_kernels: edge  # "), std::string::npos) << text.str();

  models::UpsamplerTrainOptions u;
  u.network.history = 3;
  u.bce = 0.25;
  u.mirror = false;
  std::ostringstream utext;
  WriteFields(utext, models::UpsamplerTrainOptionsFields(), u);
  EXPECT_NE(utext.str().find("network:\n  network: unet"), std::string::npos) << utext.str();
  const models::UpsamplerTrainOptions ur =
      ParseUpsamplerTrainOptions(ConfigNode::FromString(utext.str(), "u.yaml"));
  EXPECT_EQ(ur.network.history, 3);
  EXPECT_EQ(ur.bce, 0.25);
  EXPECT_FALSE(ur.mirror);
  EXPECT_THROW(ParseUpsamplerTrainOptions(ConfigNode::FromString("network: {network: vgg}\n", "u")),
               InputError);
  EXPECT_THROW(ParseUpsamplerTrainOptions(ConfigNode::FromString("loss: {bce: 0, dice: 0}\n", "u")),
               InputError);
}

// The --target flag takes the words the config files take.
TEST(TrainConfig, FlagWordsAreTheFilesWords) {
  EXPECT_EQ(models::ParseWord(models::TrainTargetWords(), "truth", "--target"),
            models::TrainTarget::kTruth);
  EXPECT_EQ(ParseTrainOptions(ConfigNode::FromString("target: truth\nloss: {perceptual: 0}\n", "t"))
                .target,
            models::TrainTarget::kTruth);
  EXPECT_THROW(models::ParseWord(models::TrainTargetWords(), "plan", "--target"), InputError);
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
