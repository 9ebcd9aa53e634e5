#include "models/reconstruction/discriminator.h"

#include <algorithm>
#include <string>

#include "models/reconstruction/generator.h"
#include "sim/core/error.h"

namespace millimap::models {
namespace {
namespace nn = torch::nn;

nn::LeakyReLU LeakyRelu() { return nn::LeakyReLU(nn::LeakyReLUOptions().negative_slope(0.2)); }

// pix2pixHD's NLayerDiscriminator with getIntermFeat: one Sequential per output.
std::vector<nn::Sequential> PatchGan(const DiscriminatorOptions& o, int input_channels) {
  const int kernel = 4, padding = 2;  // pix2pixHD: kw 4, padw ceil((kw - 1) / 2)
  std::vector<nn::Sequential> layers;
  layers.push_back(nn::Sequential(
      nn::Conv2d(nn::Conv2dOptions(input_channels, o.ndf, kernel).stride(2).padding(padding)),
      LeakyRelu()));
  int filters = o.ndf;
  for (int n = 1; n <= o.layers; ++n) {
    const int previous = filters;
    filters = std::min(filters * 2, 512);
    const int stride = n < o.layers ? 2 : 1;  // the last of these keeps the size
    layers.push_back(nn::Sequential(nn::Conv2d(nn::Conv2dOptions(previous, filters, kernel)
                                                   .stride(stride)
                                                   .padding(padding)
                                                   .bias(false)),
                                    nn::InstanceNorm2d(nn::InstanceNorm2dOptions(filters)),
                                    LeakyRelu()));
  }
  layers.push_back(nn::Sequential(
      nn::Conv2d(nn::Conv2dOptions(filters, 1, kernel).stride(1).padding(padding))));
  return layers;
}

}  // namespace

MultiscaleDiscriminatorImpl::MultiscaleDiscriminatorImpl(const DiscriminatorOptions& options,
                                                         int input_channels) {
  std::string error;
  RequireInput(options.IsValid(&error), "discriminator options", error);
  for (int k = 0; k < options.scales; ++k) {
    std::vector<nn::Sequential> layers = PatchGan(options, input_channels);
    for (size_t j = 0; j < layers.size(); ++j) {
      register_module("scale" + std::to_string(k) + "_layer" + std::to_string(j), layers[j]);
    }
    patch_gans_.push_back(std::move(layers));
  }
  InitialiseWeights(*this);
}

MultiscaleFeatures MultiscaleDiscriminatorImpl::forward(const torch::Tensor& input) {
  MultiscaleFeatures features;
  torch::Tensor x = input;
  for (size_t k = 0; k < patch_gans_.size(); ++k) {
    if (k > 0) {
      x = torch::avg_pool2d(x, /*kernel_size=*/3, /*stride=*/2, /*padding=*/1,
                            /*ceil_mode=*/false, /*count_include_pad=*/false);
    }
    PatchFeatures outputs;
    torch::Tensor h = x;
    for (auto& layer : patch_gans_[k]) {
      h = layer->forward(h);
      outputs.push_back(h);
    }
    features.push_back(std::move(outputs));
  }
  return features;
}

}  // namespace millimap::models
