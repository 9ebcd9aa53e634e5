#pragma once
// milliMap's surface classifier (Lu et al., MobiSys 2020, section 5): three 1-D convolution
// layers of 32 filters, stride 1, ELU, then a dense layer with softmax over the classes, in
// libtorch. The paper's "kernel size 32" cannot apply to a 6-bin SOI; we read it as 32 filters
// and use kernel 3 with zero padding 1 ("same"), so every layer keeps the SOI's W bins and the
// dense layer sees 32 W values (hyperparameter `kernel`, odd, padding (kernel - 1) / 2).
//
// Training: Adam, cross-entropy weighted by inverse class frequency (walls dominate survey
// sets), plus, on outlier-exposure samples (kOutlierLabel), `outlier_weight` times the
// cross-entropy from the uniform distribution to the softmax (Hendrycks et al., ICLR 2019, eq. 1
// with their lambda = 0.5), which teaches low confidence off the known classes; mini-batches of
// `batch` drawn from a permutation seeded per epoch, `epochs` passes, learning rate `lr`;
// torch::manual_seed(seed) for the initial weights and one intra-op thread, so a seed gives the
// same weights whatever the machine's thread count. Inference: the trained weights run through
// cnn_inference.h's plain forward pass (one SOI in a few microseconds); PredictLibtorch runs the
// same through libtorch, for tests. Torch-free header.

#include <memory>
#include <string>
#include <vector>

#include "models/semantic/surface_classifier.h"

namespace millimap::models {

class CnnClassifier : public SurfaceClassifier {
 public:
  // Hyperparameters {epochs, lr, batch, kernel, outlier_weight}; InputError naming an unknown key.
  explicit CnnClassifier(const Json& hyperparameters);
  ~CnnClassifier() override;

  ClassifierKind kind() const override { return ClassifierKind::kCnn; }
  bool uses_outliers() const override { return true; }
  void Train(const FeatureMatrix& x, const std::vector<int>& labels, int num_classes,
             uint64_t seed) override;
  std::vector<float> Predict(const FeatureMatrix& x) const override;
  std::string Serialise() const override;
  void Deserialise(const std::string& bytes, int num_classes, int soi_width) override;
  Json Hyperparameters() const override { return hyperparameters_; }
  std::string WeightsFile() const override { return "weights.pt"; }

  // Trainable parameters of the network (0 before Train or Deserialise).
  long NumParameters() const;
  // Predict through libtorch's own forward pass.
  std::vector<float> PredictLibtorch(const FeatureMatrix& x) const;

 private:
  struct Net;
  Json hyperparameters_;
  std::unique_ptr<Net> net_;
};

}  // namespace millimap::models
