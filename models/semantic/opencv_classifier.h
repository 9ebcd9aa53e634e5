#pragma once
// The paper's learned baselines through OpenCV's ml module: KNN (cv::ml::KNearest), SVM
// (cv::ml::SVM, C-SVC with an RBF kernel), random forest (cv::ml::RTrees) and MLP
// (cv::ml::ANN_MLP, one hidden layer, symmetric sigmoid, RPROP). Probabilities: KNN the share
// of the k neighbours' votes, the forest the share of its trees' votes, the MLP a softmax of its
// outputs; the SVM has none (one-hot).
//
// Hyperparameters (HyperparameterGrid in surface_classifier.h): knn {k}; svm {c, gamma};
// rf {max_depth, trees}; mlp {hidden, iterations}. OpenCV runs single-threaded while training,
// so a seed gives the same model whatever the thread count.

#include <memory>
#include <string>
#include <vector>

#include "models/semantic/surface_classifier.h"

namespace millimap::models {

class OpenCvClassifier : public SurfaceClassifier {
 public:
  // kind: kKnn, kSvm, kRf or kMlp. InputError naming an unknown hyperparameter.
  OpenCvClassifier(ClassifierKind kind, const Json& hyperparameters);
  ~OpenCvClassifier() override;

  ClassifierKind kind() const override { return kind_; }
  void Train(const FeatureMatrix& x, const std::vector<int>& labels, int num_classes,
             uint64_t seed) override;
  std::vector<float> Predict(const FeatureMatrix& x) const override;
  std::string Serialise() const override;
  void Deserialise(const std::string& bytes, int num_classes, int soi_width) override;
  Json Hyperparameters() const override { return hyperparameters_; }
  std::string WeightsFile() const override { return "weights.yaml"; }

 private:
  struct Model;
  ClassifierKind kind_;
  Json hyperparameters_;
  int num_classes_ = 0;
  std::unique_ptr<Model> model_;
};

}  // namespace millimap::models
