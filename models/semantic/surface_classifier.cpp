#include "models/semantic/surface_classifier.h"

#include <opencv2/core.hpp>

#include "models/semantic/cnn_classifier.h"
#include "models/semantic/opencv_classifier.h"
#include "models/semantic/rsa_classifier.h"
#include "sim/core/error.h"

namespace millimap::models {

const char* ToString(ClassifierKind kind) {
  switch (kind) {
    case ClassifierKind::kCnn:
      return "cnn";
    case ClassifierKind::kRsa:
      return "rsa";
    case ClassifierKind::kKnn:
      return "knn";
    case ClassifierKind::kSvm:
      return "svm";
    case ClassifierKind::kRf:
      return "rf";
    case ClassifierKind::kMlp:
      return "mlp";
  }
  return "?";
}

bool ParseClassifierKind(const std::string& name, ClassifierKind* kind) {
  for (ClassifierKind k : AllClassifierKinds()) {
    if (name == ToString(k)) {
      *kind = k;
      return true;
    }
  }
  return false;
}

std::vector<ClassifierKind> AllClassifierKinds() {
  return {ClassifierKind::kCnn, ClassifierKind::kRsa, ClassifierKind::kKnn,
          ClassifierKind::kSvm, ClassifierKind::kRf,  ClassifierKind::kMlp};
}

std::unique_ptr<SurfaceClassifier> MakeClassifier(ClassifierKind kind,
                                                  const Json& hyperparameters) {
  switch (kind) {
    case ClassifierKind::kCnn:
      return std::make_unique<CnnClassifier>(hyperparameters);
    case ClassifierKind::kRsa:
      if (!hyperparameters.empty()) throw InputError("rsa: takes no hyperparameters");
      return std::make_unique<RsaClassifier>();
    default:
      return std::make_unique<OpenCvClassifier>(kind, hyperparameters);
  }
}

void SetClassifierThreads(int threads) {
  torch::set_num_threads(threads);
  cv::setNumThreads(threads);
}

std::vector<Json> HyperparameterGrid(ClassifierKind kind, bool quick) {
  std::vector<Json> grid;
  switch (kind) {
    case ClassifierKind::kCnn:
      for (double lr : quick ? std::vector<double>{3e-3} : std::vector<double>{1e-3, 3e-3}) {
        grid.push_back({{"epochs", quick ? 8 : 40}, {"lr", lr}, {"batch", 64}, {"kernel", 3}});
      }
      break;
    case ClassifierKind::kRsa:
      grid.push_back(Json::object());
      break;
    case ClassifierKind::kKnn:
      for (int k : quick ? std::vector<int>{1, 5} : std::vector<int>{1, 3, 5, 9, 15}) {
        grid.push_back({{"k", k}});
      }
      break;
    case ClassifierKind::kSvm:
      for (double c : quick ? std::vector<double>{10} : std::vector<double>{1, 10, 100}) {
        for (double g : quick ? std::vector<double>{0.2} : std::vector<double>{0.05, 0.2, 1}) {
          grid.push_back({{"c", c}, {"gamma", g}});
        }
      }
      break;
    case ClassifierKind::kRf:
      for (int depth : quick ? std::vector<int>{8} : std::vector<int>{6, 12, 20}) {
        grid.push_back({{"max_depth", depth}, {"trees", quick ? 30 : 100}});
      }
      break;
    case ClassifierKind::kMlp:
      for (int hidden : quick ? std::vector<int>{16} : std::vector<int>{16, 64}) {
        grid.push_back({{"hidden", hidden}, {"iterations", quick ? 100 : 300}});
      }
      break;
  }
  return grid;
}

}  // namespace millimap::models
