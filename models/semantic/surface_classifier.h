#pragma once
// The surface classifiers of milliMap's semantic mapping (Lu et al., MobiSys 2020, section 5):
// a sample is one SOI (models/features/soi.h), W range-profile values in dB; the classes are
// wall, door, glass and lift. One interface over the 1-D CNN (libtorch, cnn_classifier.cpp) and
// the paper's baselines: RSA (peak reflectivity thresholds), KNN, SVM, random forest and MLP
// (OpenCV's ml module). Torch-free header.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sim/core/json.h"

namespace millimap::models {

enum class ClassifierKind { kCnn, kRsa, kKnn, kSvm, kRf, kMlp };

// The training label of an outlier-exposure sample (SurfaceClassifier::Train).
constexpr int kOutlierLabel = -2;

// "cnn", "rsa", "knn", "svm", "rf", "mlp".
const char* ToString(ClassifierKind kind);
// False for any other name.
bool ParseClassifierKind(const std::string& name, ClassifierKind* kind);
// Every kind, CNN first.
std::vector<ClassifierKind> AllClassifierKinds();

// Samples as rows of `cols` floats.
struct FeatureMatrix {
  int rows = 0;
  int cols = 0;
  std::vector<float> values;  // row-major
  const float* row(int i) const { return values.data() + static_cast<size_t>(i) * cols; }
};

class SurfaceClassifier {
 public:
  virtual ~SurfaceClassifier() = default;
  virtual ClassifierKind kind() const = 0;
  // Whether Train and Predict want standardised features (zero mean, unit variance per bin);
  // RSA reads the raw peak in dB.
  virtual bool standardised() const { return true; }
  // Whether Train learns from outliers (kOutlierLabel rows); the others never see them.
  virtual bool uses_outliers() const { return false; }
  // Trains on labels 0 .. num_classes - 1 (each present at least once). A label of
  // kOutlierLabel marks an out-of-set sample for outlier exposure (Hendrycks et al., ICLR 2019):
  // only classifiers whose uses_outliers() is true receive them. Deterministic for a seed,
  // whatever the thread count.
  virtual void Train(const FeatureMatrix& x, const std::vector<int>& labels, int num_classes,
                     uint64_t seed) = 0;
  // Class probabilities, rows x num_classes row-major. Where the method has no probability
  // model (RSA, SVM) the row is one-hot; KNN gives its neighbours' votes, the forest its trees'.
  virtual std::vector<float> Predict(const FeatureMatrix& x) const = 0;
  // The trained model as bytes (the weights file of a model folder), and back.
  virtual std::string Serialise() const = 0;
  virtual void Deserialise(const std::string& bytes, int num_classes, int soi_width) = 0;
  // The hyperparameters it was made with.
  virtual Json Hyperparameters() const = 0;
  // Name of its weights file in a model folder ("weights.pt", "weights.yaml", "weights.json").
  virtual std::string WeightsFile() const = 0;
};

// A classifier of `kind` with `hyperparameters` (keys of HyperparameterGrid; missing keys take
// their defaults). InputError naming an unknown key.
std::unique_ptr<SurfaceClassifier> MakeClassifier(ClassifierKind kind,
                                                  const Json& hyperparameters = Json::object());

// Intra-op threads of libtorch and OpenCV for inference (the benchmark's one core).
void SetClassifierThreads(int threads);

// The candidates cross-validation chooses from (quick: a smaller grid and fewer epochs, for
// tests and `experiment semantic --quick`).
std::vector<Json> HyperparameterGrid(ClassifierKind kind, bool quick);

}  // namespace millimap::models
