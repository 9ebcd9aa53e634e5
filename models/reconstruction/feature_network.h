#pragma once
// The feature network of the perceptual loss (torch API). pix2pixHD and milliMap compare VGG19
// activations of the generated and the target image (Johnson et al., ECCV 2016); no pretrained
// VGG can be downloaded here, so the project trains its own on its own map patches: a denoising
// autoencoder (Vincent et al., ICML 2008) of the target maps. Its input is a target patch
// (lidar or truth) with a share of its occupied cells turned free; it learns to restore them,
// so its encoder's features describe walls and their continuation.
//
// Encoder: three stride-2 4 x 4 convs, 1 -> 16 -> 32 -> 32 filters (64 px -> 8 px), instance
// norm after the first, LeakyReLU 0.2; decoder: three stride-2 transposed convs back, tanh.
// The perceptual loss is sum_k w_k mean |E_k(generated) - E_k(target)| over the encoder's three
// activations E_k with pix2pixHD's rising layer weights (1/4, 1/2, 1), times its weight.

#include <torch/torch.h>

#include <cstdint>
#include <vector>

namespace millimap::models {

class FeatureNetworkImpl : public torch::nn::Module {
 public:
  FeatureNetworkImpl();
  // [N, 1, P, P] in [-1, 1] -> the encoder's activations, shallowest first.
  std::vector<torch::Tensor> Features(const torch::Tensor& maps);
  // The restored map, [N, 1, P, P] in [-1, 1].
  torch::Tensor forward(const torch::Tensor& maps);

 private:
  std::vector<torch::nn::Sequential> encoder_;
  torch::nn::Sequential decoder_{nullptr};
};
TORCH_MODULE(FeatureNetwork);

// The perceptual distance between generated and target maps through a trained, frozen network.
torch::Tensor PerceptualLoss(FeatureNetwork& network, const torch::Tensor& generated,
                             const torch::Tensor& target);

// The restoration loss: the mean of w |restored - clean| over the cells, weighted by w =
// occupied_weight where the clean cell is occupied and 1 elsewhere, divided by the mean weight
// (so a weight of 1 is the plain L1).
torch::Tensor RestorationLoss(const torch::Tensor& restored, const torch::Tensor& clean,
                              double occupied_weight);

// The inverse class frequency of occupied cells in `targets` (8-bit map pixels): the number of
// other cells over the number of occupied ones; 1 when none is occupied.
double OccupiedBalanceWeight(const torch::Tensor& targets);

// The denoising input: `maps` (encoded, [-1, 1]) with each occupied cell (value below the
// occupied/unknown midpoint) turned free with probability `drop_fraction`, drawn from
// Random(seed, stream) (sim/core/random.h), so a resumed training draws the same masks.
torch::Tensor CorruptMaps(const torch::Tensor& maps, double drop_fraction, uint64_t seed,
                          uint64_t stream);

}  // namespace millimap::models
