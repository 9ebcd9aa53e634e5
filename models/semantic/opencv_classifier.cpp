#include "models/semantic/opencv_classifier.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>

#include "sim/core/error.h"

namespace millimap::models {
namespace {

// The defaults and the only keys each kind accepts.
Json Defaults(ClassifierKind kind) {
  switch (kind) {
    case ClassifierKind::kKnn:
      return {{"k", 5}};
    case ClassifierKind::kSvm:
      return {{"c", 10.0}, {"gamma", 0.2}};
    case ClassifierKind::kRf:
      return {{"max_depth", 12}, {"trees", 100}};
    case ClassifierKind::kMlp:
      return {{"hidden", 32}, {"iterations", 300}};
    default:
      break;
  }
  throw std::invalid_argument("OpenCvClassifier: not an OpenCV kind");
}

cv::Mat Samples(const FeatureMatrix& x) {
  return cv::Mat(x.rows, x.cols, CV_32F, const_cast<float*>(x.values.data())).clone();
}

// Runs `work` with OpenCV single-threaded, then restores the thread count.
template <typename F>
void SingleThreaded(F work) {
  const int threads = cv::getNumThreads();
  cv::setNumThreads(1);
  try {
    work();
  } catch (...) {
    cv::setNumThreads(threads);
    throw;
  }
  cv::setNumThreads(threads);
}

}  // namespace

struct OpenCvClassifier::Model {
  cv::Ptr<cv::ml::StatModel> stat;
};

OpenCvClassifier::OpenCvClassifier(ClassifierKind kind, const Json& hyperparameters)
    : kind_(kind), hyperparameters_(Defaults(kind)), model_(std::make_unique<Model>()) {
  for (const auto& [key, value] : hyperparameters.items()) {
    if (!hyperparameters_.contains(key)) {
      throw InputError(std::string(ToString(kind)) + " hyperparameter '" + key +
                       "': unknown (expected one of " + hyperparameters_.dump() + ")");
    }
    hyperparameters_[key] = value;
  }
}

OpenCvClassifier::~OpenCvClassifier() = default;

void OpenCvClassifier::Train(const FeatureMatrix& x, const std::vector<int>& labels,
                             int num_classes, uint64_t seed) {
  num_classes_ = num_classes;
  const cv::Mat samples = Samples(x);
  cv::Mat responses(x.rows, 1, CV_32S);
  for (int i = 0; i < x.rows; ++i) responses.at<int>(i) = labels[i];
  const Json& h = hyperparameters_;
  SingleThreaded([&] {
    cv::theRNG().state = seed | 1;  // the forest's and the MLP's draws
    if (kind_ == ClassifierKind::kKnn) {
      auto knn = cv::ml::KNearest::create();
      knn->setDefaultK(h["k"].get<int>());
      knn->setIsClassifier(true);
      knn->train(cv::ml::TrainData::create(samples, cv::ml::ROW_SAMPLE, responses));
      model_->stat = knn;
    } else if (kind_ == ClassifierKind::kSvm) {
      auto svm = cv::ml::SVM::create();
      svm->setType(cv::ml::SVM::C_SVC);
      svm->setKernel(cv::ml::SVM::RBF);
      svm->setC(h["c"].get<double>());
      svm->setGamma(h["gamma"].get<double>());
      svm->setTermCriteria({cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, 20000, 1e-4});
      svm->train(cv::ml::TrainData::create(samples, cv::ml::ROW_SAMPLE, responses));
      model_->stat = svm;
    } else if (kind_ == ClassifierKind::kRf) {
      auto rf = cv::ml::RTrees::create();
      rf->setMaxDepth(h["max_depth"].get<int>());
      rf->setMinSampleCount(2);
      rf->setActiveVarCount(0);  // sqrt of the number of features
      rf->setCalculateVarImportance(false);
      rf->setTermCriteria({cv::TermCriteria::MAX_ITER, h["trees"].get<int>(), 0});
      rf->train(cv::ml::TrainData::create(samples, cv::ml::ROW_SAMPLE, responses));
      model_->stat = rf;
    } else {
      auto mlp = cv::ml::ANN_MLP::create();
      mlp->setLayerSizes(std::vector<int>{x.cols, h["hidden"].get<int>(), num_classes});
      mlp->setActivationFunction(cv::ml::ANN_MLP::SIGMOID_SYM, 1, 1);
      mlp->setTrainMethod(cv::ml::ANN_MLP::RPROP);
      mlp->setTermCriteria(
          {cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, h["iterations"].get<int>(), 1e-6});
      cv::Mat targets(x.rows, num_classes, CV_32F, cv::Scalar(-1));
      for (int i = 0; i < x.rows; ++i) targets.at<float>(i, labels[i]) = 1;
      mlp->train(cv::ml::TrainData::create(samples, cv::ml::ROW_SAMPLE, targets));
      model_->stat = mlp;
    }
  });
}

std::vector<float> OpenCvClassifier::Predict(const FeatureMatrix& x) const {
  if (model_->stat.empty()) throw std::logic_error("OpenCvClassifier: not trained");
  const int k = num_classes_;
  std::vector<float> out(static_cast<size_t>(x.rows) * k, 0.0f);
  if (x.rows == 0) return out;
  const cv::Mat samples = Samples(x);
  if (kind_ == ClassifierKind::kKnn) {
    const auto knn = model_->stat.dynamicCast<cv::ml::KNearest>();
    const int neighbours = knn->getDefaultK();
    cv::Mat results, responses, distances;
    knn->findNearest(samples, neighbours, results, responses, distances);
    for (int i = 0; i < x.rows; ++i) {
      for (int j = 0; j < responses.cols; ++j) {
        const int c = static_cast<int>(std::lround(responses.at<float>(i, j)));
        out[static_cast<size_t>(i) * k + c] += 1.0f / responses.cols;
      }
    }
  } else if (kind_ == ClassifierKind::kRf) {
    cv::Mat votes;
    model_->stat.dynamicCast<cv::ml::RTrees>()->getVotes(samples, votes, 0);
    // Row 0 holds the class labels of the columns.
    for (int i = 0; i < x.rows; ++i) {
      double total = 0;
      for (int j = 0; j < votes.cols; ++j) total += votes.at<int>(i + 1, j);
      for (int j = 0; j < votes.cols; ++j) {
        out[static_cast<size_t>(i) * k + votes.at<int>(0, j)] =
            static_cast<float>(votes.at<int>(i + 1, j) / std::max(1.0, total));
      }
    }
  } else if (kind_ == ClassifierKind::kMlp) {
    cv::Mat outputs;
    model_->stat->predict(samples, outputs);
    for (int i = 0; i < x.rows; ++i) {
      float top = -1e30f;
      for (int c = 0; c < k; ++c) top = std::max(top, outputs.at<float>(i, c));
      double sum = 0;
      for (int c = 0; c < k; ++c) sum += std::exp(outputs.at<float>(i, c) - top);
      for (int c = 0; c < k; ++c) {
        out[static_cast<size_t>(i) * k + c] =
            static_cast<float>(std::exp(outputs.at<float>(i, c) - top) / sum);
      }
    }
  } else {
    cv::Mat predicted;
    model_->stat->predict(samples, predicted);
    for (int i = 0; i < x.rows; ++i) {
      out[static_cast<size_t>(i) * k + static_cast<int>(std::lround(predicted.at<float>(i)))] = 1;
    }
  }
  return out;
}

std::string OpenCvClassifier::Serialise() const {
  if (model_->stat.empty()) throw std::logic_error("OpenCvClassifier: not trained");
  cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  fs << "model"
     << "{";
  model_->stat->write(fs);
  fs << "}";
  return fs.releaseAndGetString();
}

void OpenCvClassifier::Deserialise(const std::string& bytes, int num_classes, int soi_width) {
  num_classes_ = num_classes;
  try {
    cv::FileStorage fs(bytes, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    const cv::FileNode node = fs["model"];
    if (node.empty()) throw InputError("OpenCV weights: no 'model' node");
    cv::Ptr<cv::ml::StatModel> stat;
    if (kind_ == ClassifierKind::kKnn) stat = cv::ml::KNearest::create();
    if (kind_ == ClassifierKind::kSvm) stat = cv::ml::SVM::create();
    if (kind_ == ClassifierKind::kRf) stat = cv::ml::RTrees::create();
    if (kind_ == ClassifierKind::kMlp) stat = cv::ml::ANN_MLP::create();
    stat->read(node);
    if (!stat->isTrained()) throw InputError("OpenCV weights: the model is not trained");
    if (stat->getVarCount() != soi_width) {
      throw InputError("OpenCV weights: a model of SOI width " +
                       std::to_string(stat->getVarCount()) + ", expected " +
                       std::to_string(soi_width));
    }
    model_->stat = stat;
  } catch (const cv::Exception& e) {
    throw InputError(std::string("OpenCV weights: ") + e.what());
  }
}

}  // namespace millimap::models
