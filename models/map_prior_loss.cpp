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

torch::Tensor EdgeDetectorKernels() {
  const float k[3][9] = {
      {-1, 0, 1, -2, 0, 2, -1, 0, 1},  // Sobel x
      {-1, -2, -1, 0, 0, 0, 1, 2, 1},  // Sobel y
      {0, 1, 0, 1, -4, 1, 0, 1, 0},    // Laplacian
  };
  return torch::from_blob(const_cast<float*>(&k[0][0]), {3, 1, 3, 3}, torch::kFloat32).clone();
}

torch::Tensor KernelResponses(const torch::Tensor& images, const torch::Tensor& kernels) {
  TORCH_CHECK(images.dim() == 4 && images.size(1) == 1, "KernelResponses expects [N, 1, H, W]");
  return torch::conv2d(images, kernels.to(images.options()), /*bias=*/{}, /*stride=*/1,
                       /*padding=*/1);
}

torch::Tensor LineResponses(const torch::Tensor& images) {
  return KernelResponses(images, LineDetectorKernels());
}

torch::Tensor KernelPriorLoss(const torch::Tensor& generated, const torch::Tensor& target,
                              const torch::Tensor& kernels) {
  return torch::l1_loss(KernelResponses(generated, kernels),
                        KernelResponses(target.detach(), kernels));
}

torch::Tensor MapPriorLoss(const torch::Tensor& generated, const torch::Tensor& target) {
  return KernelPriorLoss(generated, target, LineDetectorKernels());
}

}  // namespace millimap::models
