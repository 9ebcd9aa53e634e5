#pragma once
// The adversarial terms of pix2pixHD (Wang et al., CVPR 2018), torch API:
// - least-squares GAN (Mao et al., ICCV 2017): per scale the mean squared distance of the score
//   map to 1 (real) or 0 (fake), summed over the scales;
// - feature matching: sum over scales k and intermediate layers j of
//   (1 / K) (4 / (layers + 1)) mean |D_kj(s, G(s)) - D_kj(s, x)|, the real features detached.

#include <torch/torch.h>

#include "models/reconstruction/discriminator.h"

namespace millimap::models {

torch::Tensor LeastSquaresGanLoss(const MultiscaleFeatures& scores, bool real);

// `layers`: the PatchGANs' n_layers (DiscriminatorOptions::layers).
torch::Tensor FeatureMatchingLoss(const MultiscaleFeatures& fake, const MultiscaleFeatures& real,
                                  int layers);

}  // namespace millimap::models
