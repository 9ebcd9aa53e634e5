#include "models/reconstruction/gan_losses.h"

namespace millimap::models {

torch::Tensor LeastSquaresGanLoss(const MultiscaleFeatures& scores, bool real) {
  torch::Tensor loss = torch::zeros({}, scores.front().back().options());
  for (const PatchFeatures& scale : scores) {
    const torch::Tensor& score = scale.back();
    loss = loss + torch::mse_loss(score, torch::full_like(score, real ? 1.0 : 0.0));
  }
  return loss;
}

torch::Tensor FeatureMatchingLoss(const MultiscaleFeatures& fake, const MultiscaleFeatures& real,
                                  int layers) {
  const double scale_weight = 1.0 / static_cast<double>(fake.size());
  const double layer_weight = 4.0 / (layers + 1.0);
  torch::Tensor loss = torch::zeros({}, fake.front().back().options());
  for (size_t k = 0; k < fake.size(); ++k) {
    for (size_t j = 0; j + 1 < fake[k].size(); ++j) {
      loss = loss + scale_weight * layer_weight * torch::l1_loss(fake[k][j], real[k][j].detach());
    }
  }
  return loss;
}

}  // namespace millimap::models
