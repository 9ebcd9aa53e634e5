// Output shapes of the generators, the multiscale discriminator and the feature network for
// every configuration the options allow at the 64 px patch, and pix2pixHD's initialisation.

#include <gtest/gtest.h>

#include "models/reconstruction/discriminator.h"
#include "models/reconstruction/feature_network.h"
#include "models/reconstruction/generator.h"
#include "models/reconstruction/patch_scoring.h"
#include "sim/core/error.h"
#include "sim/core/ros_map.h"

namespace millimap::models {
namespace {

TEST(Generator, GlobalKeepsThePatchShapeForEveryDepthAndWidth) {
  torch::manual_seed(1);
  const torch::Tensor input = torch::rand({2, 2, 64, 64}) * 2 - 1;
  for (const int downsamplings : {1, 2, 3, 4}) {
    for (const int blocks : {0, 1, 3}) {
      for (const int ngf : {4, 8}) {
        GeneratorOptions o;
        o.ngf = ngf;
        o.downsamplings = downsamplings;
        o.blocks = blocks;
        const torch::Tensor out = MakeGenerator(o)->forward(input);
        ASSERT_EQ(out.sizes(), (torch::IntArrayRef{2, 1, 64, 64}))
            << "ngf " << ngf << " downsamplings " << downsamplings << " blocks " << blocks;
        // tanh: the output lies in [-1, 1].
        EXPECT_LE(out.abs().max().item<float>(), 1.0f);
      }
    }
  }
}

TEST(Generator, InputSkipFeedsTheInputToTheOutputConvAtFullResolution) {
  torch::manual_seed(4);
  const torch::Tensor input = torch::rand({2, 2, 64, 64}) * 2 - 1;
  for (const int downsamplings : {1, 3, 4}) {
    GeneratorOptions o;
    o.ngf = 4;
    o.downsamplings = downsamplings;
    o.input_skip = true;
    const std::shared_ptr<Generator> g = MakeGenerator(o);
    // The output conv sees the upsampled features, then the input's channels. With only the
    // centre tap of the radar channel set, the output is tanh of the radar map, pixel for pixel:
    // no path through the bottleneck could carry that.
    torch::Tensor weight, bias;
    for (const auto& p : g->named_parameters()) {
      if (p.key() == "head.1.weight") weight = p.value();
      if (p.key() == "head.1.bias") bias = p.value();
    }
    ASSERT_TRUE(weight.defined() && bias.defined());
    ASSERT_EQ(weight.sizes(), (torch::IntArrayRef{1, o.ngf + 2, 7, 7}));
    {
      torch::NoGradGuard no_grad;
      weight.zero_();
      bias.zero_();
      weight[0][o.ngf][3][3] = 1.0;
    }
    const torch::Tensor out = g->forward(input);
    EXPECT_LT((out[0][0] - input[0][0].tanh()).abs().max().item<float>(), 1e-6)
        << downsamplings << " downsamplings";
  }
  GeneratorOptions unet;
  unet.kind = GeneratorKind::kUNet;
  unet.input_skip = true;
  EXPECT_THROW(MakeGenerator(unet), InputError);  // the U-Net has its own skips
}

TEST(GenerateMaps, ALonePatchComesOutAsItDoesInABatch) {
  // The default generator (128 filters at 8 x 8 px: what libtorch runs on its native conv for
  // a batch of one), its output conv scaled up so that the maps hold all three states.
  torch::manual_seed(5);
  const std::shared_ptr<Generator> generator = MakeGenerator(GeneratorOptions{});
  generator->eval();
  {
    torch::NoGradGuard no_grad;
    for (auto& p : generator->parameters()) {
      if (p.dim() == 4 && p.size(0) == 1) p.mul_(50);  // the last 7 x 7 conv, 16 -> 1
    }
  }
  const torch::Tensor input = torch::rand({3, 2, 64, 64}) * 2 - 1;
  const std::vector<cv::Mat> batched = GenerateMaps(*generator, input, 3);
  const std::vector<cv::Mat> alone = GenerateMaps(*generator, input.narrow(0, 1, 1), 1);
  ASSERT_EQ(alone.size(), 1u);
  ASSERT_EQ(batched.size(), 3u);
  for (const uint8_t level : {kOccupiedPixel, kUnknownPixel, kFreePixel}) {
    EXPECT_GT(cv::countNonZero(batched[1] == level), 50) << int(level);
  }
  // The pixels agree but where a value lies within float rounding of a threshold.
  EXPECT_LE(cv::countNonZero(alone[0] != batched[1]), 2);
}

TEST(Generator, UNetKeepsThePatchShapeForEveryLevelCount) {
  torch::manual_seed(2);
  const torch::Tensor input = torch::rand({3, 2, 64, 64});
  for (int levels = 1; levels <= 6; ++levels) {
    GeneratorOptions o;
    o.kind = GeneratorKind::kUNet;
    o.ngf = 4;
    o.downsamplings = levels;
    EXPECT_EQ(MakeGenerator(o)->forward(input).sizes(), (torch::IntArrayRef{3, 1, 64, 64}))
        << levels << " levels";
  }
}

TEST(Generator, OtherChannelCountsAndPatchSizes) {
  GeneratorOptions o;
  o.ngf = 4;
  o.input_channels = 3;
  o.output_channels = 2;
  o.patch_size = 32;
  EXPECT_EQ(MakeGenerator(o)->forward(torch::zeros({1, 3, 32, 32})).sizes(),
            (torch::IntArrayRef{1, 2, 32, 32}));
}

TEST(Generator, RejectsAPatchTheDownsamplingsDoNotDivide) {
  GeneratorOptions o;
  o.downsamplings = 4;
  o.patch_size = 40;
  EXPECT_THROW(MakeGenerator(o), InputError);
}

TEST(Generator, InitialisesConvWeightsAsPix2PixHD) {
  // weights_init: N(0, 0.02) for convs; the last conv's bias 0.
  torch::manual_seed(3);
  GeneratorOptions o;
  o.ngf = 32;
  const auto g = MakeGenerator(o);
  for (const auto& p : g->named_parameters()) {
    if (p.key().find("weight") == std::string::npos || p.value().numel() < 2000) continue;
    EXPECT_NEAR(p.value().std().item<double>(), 0.02, 0.002) << p.key();
    EXPECT_NEAR(p.value().mean().item<double>(), 0.0, 0.002) << p.key();
  }
  // Convs before instance norm carry no bias: only the last conv has one.
  int biases = 0;
  for (const auto& p : g->named_parameters()) biases += p.key().find("bias") != std::string::npos;
  EXPECT_EQ(biases, 1);
}

TEST(MultiscaleDiscriminator, FeatureShapesAtEveryScale) {
  // 64 px through pix2pixHD's NLayerDiscriminator (kernel 4, padding 2): stride 2 gives
  // floor((s + 4 - 4) / 2) + 1, stride 1 gives s + 1. Scale k sees the input pooled k times.
  for (const int scales : {1, 2, 3}) {
    DiscriminatorOptions o;
    o.scales = scales;
    o.ndf = 8;
    MultiscaleDiscriminator d(o, 3);
    const MultiscaleFeatures f = d->forward(torch::rand({2, 3, 64, 64}));
    ASSERT_EQ(static_cast<int>(f.size()), scales);
    int size = 64;
    for (int k = 0; k < scales; ++k) {
      ASSERT_EQ(f[k].size(), 5u);  // layers + 2 outputs
      int s = size / 2 + 1, filters = 8;
      EXPECT_EQ(f[k][0].sizes(), (torch::IntArrayRef{2, filters, s, s}));
      s = s / 2 + 1;
      EXPECT_EQ(f[k][1].sizes(), (torch::IntArrayRef{2, 16, s, s}));
      s = s / 2 + 1;
      EXPECT_EQ(f[k][2].sizes(), (torch::IntArrayRef{2, 32, s, s}));
      EXPECT_EQ(f[k][3].sizes(), (torch::IntArrayRef{2, 64, s + 1, s + 1}));
      EXPECT_EQ(f[k][4].sizes(), (torch::IntArrayRef{2, 1, s + 2, s + 2}));
      size = (size + 1) / 2;  // avg_pool2d(3, 2, 1)
    }
  }
}

TEST(FeatureNetwork, EncoderFeaturesAndRestoredMap) {
  FeatureNetwork net;
  const torch::Tensor maps = torch::rand({2, 1, 64, 64});
  const std::vector<torch::Tensor> f = net->Features(maps);
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[0].sizes(), (torch::IntArrayRef{2, 16, 32, 32}));
  EXPECT_EQ(f[1].sizes(), (torch::IntArrayRef{2, 32, 16, 16}));
  EXPECT_EQ(f[2].sizes(), (torch::IntArrayRef{2, 32, 8, 8}));
  EXPECT_EQ(net->forward(maps).sizes(), (torch::IntArrayRef{2, 1, 64, 64}));
}

}  // namespace
}  // namespace millimap::models
