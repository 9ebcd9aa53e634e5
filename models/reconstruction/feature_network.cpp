#include "models/reconstruction/feature_network.h"

#include <string>

#include "models/reconstruction/generator.h"
#include "models/reconstruction/map_encoding.h"
#include "models/reconstruction/subpixel_conv_transpose.h"
#include "sim/core/random.h"

namespace millimap::models {
namespace {
namespace nn = torch::nn;

constexpr int kFilters[3] = {16, 32, 32};
constexpr double kLayerWeights[3] = {0.25, 0.5, 1.0};  // pix2pixHD's VGG weights rise with depth

nn::LeakyReLU LeakyRelu() { return nn::LeakyReLU(nn::LeakyReLUOptions().negative_slope(0.2)); }

nn::Conv2d Down(int in, int out, bool bias) {
  return nn::Conv2d(nn::Conv2dOptions(in, out, 4).stride(2).padding(1).bias(bias));
}

SubpixelConvTranspose2d Up(int in, int out, bool bias) {
  return SubpixelConvTranspose2d(
      nn::ConvTranspose2dOptions(in, out, 4).stride(2).padding(1).bias(bias));
}

nn::InstanceNorm2d Norm(int channels) {
  return nn::InstanceNorm2d(nn::InstanceNorm2dOptions(channels));
}

}  // namespace

FeatureNetworkImpl::FeatureNetworkImpl() {
  encoder_.push_back(nn::Sequential(Down(1, kFilters[0], true), LeakyRelu()));
  encoder_.push_back(nn::Sequential(Down(kFilters[0], kFilters[1], false), Norm(kFilters[1]),
                                    LeakyRelu()));
  encoder_.push_back(nn::Sequential(Down(kFilters[1], kFilters[2], false), Norm(kFilters[2]),
                                    LeakyRelu()));
  for (size_t i = 0; i < encoder_.size(); ++i) {
    register_module("encoder" + std::to_string(i), encoder_[i]);
  }
  decoder_ = register_module(
      "decoder",
      nn::Sequential(Up(kFilters[2], kFilters[1], false), Norm(kFilters[1]), nn::ReLU(),
                     Up(kFilters[1], kFilters[0], false), Norm(kFilters[0]), nn::ReLU(),
                     Up(kFilters[0], 1, true), nn::Tanh()));
  InitialiseWeights(*this);
}

std::vector<torch::Tensor> FeatureNetworkImpl::Features(const torch::Tensor& maps) {
  std::vector<torch::Tensor> features;
  torch::Tensor x = maps;
  for (auto& layer : encoder_) {
    x = layer->forward(x);
    features.push_back(x);
  }
  return features;
}

torch::Tensor FeatureNetworkImpl::forward(const torch::Tensor& maps) {
  return decoder_->forward(Features(maps).back());
}

torch::Tensor PerceptualLoss(FeatureNetwork& network, const torch::Tensor& generated,
                             const torch::Tensor& target) {
  const std::vector<torch::Tensor> a = network->Features(generated);
  std::vector<torch::Tensor> b;
  {
    torch::NoGradGuard no_grad;
    b = network->Features(target);
  }
  torch::Tensor loss = torch::zeros({}, generated.options());
  for (size_t k = 0; k < a.size(); ++k) loss = loss + kLayerWeights[k] * torch::l1_loss(a[k], b[k]);
  return loss;
}

torch::Tensor RestorationLoss(const torch::Tensor& restored, const torch::Tensor& clean,
                              double occupied_weight) {
  const torch::Tensor occupied = clean.lt(kOccupiedBelow).to(clean.scalar_type());
  const torch::Tensor weight = 1.0 + (occupied_weight - 1.0) * occupied;
  return (weight * (restored - clean).abs()).sum() / weight.sum();
}

double OccupiedBalanceWeight(const torch::Tensor& targets) {
  const double occupied = targets.lt(0.5 * (kOccupiedPixel + kUnknownPixel)).sum().item<double>();
  return occupied > 0 ? (static_cast<double>(targets.numel()) - occupied) / occupied : 1.0;
}

torch::Tensor CorruptMaps(const torch::Tensor& maps, double drop_fraction, uint64_t seed,
                          uint64_t stream) {
  torch::Tensor out = maps.contiguous().clone();
  float* v = out.data_ptr<float>();
  Random random(seed, stream);
  for (int64_t i = 0; i < out.numel(); ++i) {
    if (v[i] < kOccupiedBelow && random.Bernoulli(drop_fraction)) v[i] = kFreeLevel;
  }
  return out;
}

}  // namespace millimap::models
