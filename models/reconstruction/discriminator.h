#pragma once
// pix2pixHD's multiscale PatchGAN discriminator (Wang et al., CVPR 2018; milliMap's released
// code), torch API: K PatchGANs of `layers` stride-2 4 x 4 convs (ndf filters doubling up to
// 512, instance norm after all but the first, LeakyReLU 0.2), one stride-1 conv and a 1-filter
// stride-1 conv giving a map of real/fake scores. PatchGAN k sees the input average-pooled
// (3 x 3, stride 2) k times. Its input is the condition concatenated with a map.

#include <torch/torch.h>

#include <vector>

#include "models/options/reconstruction_options.h"

namespace millimap::models {

// Every intermediate output of one PatchGAN, the last being its score map.
using PatchFeatures = std::vector<torch::Tensor>;
// One PatchFeatures per scale, finest first.
using MultiscaleFeatures = std::vector<PatchFeatures>;

class MultiscaleDiscriminatorImpl : public torch::nn::Module {
 public:
  // `input_channels`: the condition's channels plus the map's.
  MultiscaleDiscriminatorImpl(const DiscriminatorOptions& options, int input_channels);
  MultiscaleFeatures forward(const torch::Tensor& input);
  int scales() const { return static_cast<int>(patch_gans_.size()); }

 private:
  std::vector<std::vector<torch::nn::Sequential>> patch_gans_;  // [scale][layer]
};
TORCH_MODULE(MultiscaleDiscriminator);

}  // namespace millimap::models
