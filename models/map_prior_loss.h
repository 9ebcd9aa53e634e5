#pragma once
// The "map prior" loss of milliMap (Lu et al., MobiSys 2020, section 4.3, and the released
// ChristopherLu/milliMap code): generated and target maps are each convolved with M = 4 fixed
// 3x3 line detectors (0, 45, 90, 135 degrees, zero padding), and the loss is the mean L1
// distance between the responses. Its ablation swaps the line detectors for edge detectors
// (Sobel x, Sobel y and the 4-neighbour Laplacian; Gonzalez & Woods, Digital Image Processing,
// ch. 10). Torch API: include only from models/.

#include <torch/torch.h>

namespace millimap::models {

// The four kernels as a [4, 1, 3, 3] float tensor, in the order horizontal, vertical,
// anti-diagonal, diagonal (ChristopherLu/milliMap, the paper's released code).
torch::Tensor LineDetectorKernels();

// The ablation's edge detectors as a [3, 1, 3, 3] float tensor: Sobel x
// [[-1,0,1],[-2,0,2],[-1,0,1]], Sobel y (its transpose) and the Laplacian
// [[0,1,0],[1,-4,1],[0,1,0]].
torch::Tensor EdgeDetectorKernels();

// Responses of single-channel images [N, 1, H, W] to the four detectors: [N, 4, H, W].
torch::Tensor LineResponses(const torch::Tensor& images);

// Responses of single-channel images to `kernels` [M, 1, 3, 3] (zero padding): [N, M, H, W].
torch::Tensor KernelResponses(const torch::Tensor& images, const torch::Tensor& kernels);

// mean |L(generated) - L(target)| over batch, detectors and pixels; differentiable in `generated`.
torch::Tensor MapPriorLoss(const torch::Tensor& generated, const torch::Tensor& target);

// The same distance with any fixed kernels (line or edge detectors).
torch::Tensor KernelPriorLoss(const torch::Tensor& generated, const torch::Tensor& target,
                              const torch::Tensor& kernels);

}  // namespace millimap::models
