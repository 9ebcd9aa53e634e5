#pragma once
// RSA, milliMap's simplest baseline: a surface's class from its peak reflectivity alone (the
// SOI's largest value, dB). The classes are ordered by their median peak in the training set;
// between each neighbouring pair one threshold, the one that best separates that pair's
// training samples (balanced accuracy, the midpoint between the two values it falls between).
// The shape of the SOI is ignored, which is what the other classifiers improve on.

#include <string>
#include <vector>

#include "models/semantic/surface_classifier.h"

namespace millimap::models {

class RsaClassifier : public SurfaceClassifier {
 public:
  ClassifierKind kind() const override { return ClassifierKind::kRsa; }
  bool standardised() const override { return false; }
  void Train(const FeatureMatrix& x, const std::vector<int>& labels, int num_classes,
             uint64_t seed) override;
  std::vector<float> Predict(const FeatureMatrix& x) const override;
  std::string Serialise() const override;
  void Deserialise(const std::string& bytes, int num_classes, int soi_width) override;
  Json Hyperparameters() const override { return Json::object(); }
  std::string WeightsFile() const override { return "weights.json"; }

  const std::vector<int>& order() const { return order_; }
  const std::vector<double>& thresholds() const { return thresholds_; }

 private:
  int num_classes_ = 0;
  std::vector<int> order_;          // classes by increasing median peak
  std::vector<double> thresholds_;  // between order_[i] and order_[i + 1], dB
};

}  // namespace millimap::models
