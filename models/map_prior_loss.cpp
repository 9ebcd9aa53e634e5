#include "models/map_prior_loss.h"

namespace millimap::models {

torch::Tensor LineDetectorKernels() {
  const float k[4][9] = {
      {-1, -1, -1, 2, 2, 2, -1, -1, -1},  // horizontal
      {-1, 2, -1, -1, 2, -1, -1, 2, -1},  // vertical
      {-1, -1, 2, -1, 2, -1, 2, -1, -1},  // anti-diagonal
      {2, -1, -1, -1, 2, -1, -1, -1, 2},  // diagonal
  };
  return torch::from_blob(const_cast<float*>(&k[0][0]), {4, 1, 3, 3}, torch::kFloat32).clone();
}

torch::Tensor LineResponses(const torch::Tensor& images) {
  TORCH_CHECK(images.dim() == 4 && images.size(1) == 1, "LineResponses expects [N, 1, H, W]");
  const torch::Tensor kernels = LineDetectorKernels().to(images.options());
  return torch::conv2d(images, kernels, /*bias=*/{}, /*stride=*/1, /*padding=*/1);
}

torch::Tensor MapPriorLoss(const torch::Tensor& generated, const torch::Tensor& target) {
  return torch::l1_loss(LineResponses(generated), LineResponses(target.detach()));
}

}  // namespace millimap::models
