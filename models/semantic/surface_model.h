#pragma once
// A trained surface classifier as a folder: `model.json`, the sidecar that says what the model
// reads and how it was made, beside the classifier's weights file (weights.pt, weights.yaml or
// weights.json, surface_classifier.h). Sidecar keys:
//   format: millimap-surface-classifier, version: 1
//   classifier: cnn | rsa | knn | svm | rf | mlp;  hyperparameters: {...}
//   classes: [wall, door, glass, lift]  (the classifier's outputs, in order)
//   soi: {width, search_min_m, search_max_m, group_gap_s}  (models/features/soi_dataset.h)
//   profile: {bin_m, unit}  (the range profiles it was trained on)
//   standardise: {mean: [W], std: [W]}  (per SOI bin, from the training set; RSA: none)
//   unknown_threshold: a top probability under it is "unknown" (out of set)
//   training: {runs, seed, samples per class, cross-validation scores}
// Torch-free header.

#include <memory>
#include <string>
#include <vector>

#include "models/features/classification_report.h"
#include "models/features/soi_dataset.h"
#include "models/semantic/surface_classifier.h"
#include "sim/core/json.h"
#include "sim/core/semantic_class.h"

namespace millimap::models {

// The classes a surface classifier tells apart, in output order: wall, door, glass, lift.
const std::vector<SemanticClass>& KnownSurfaceClasses();
// Index of `c` in KnownSurfaceClasses(), or -1 (other).
int KnownClassIndex(SemanticClass c);
// {"wall", "door", "glass", "lift"}.
std::vector<std::string> KnownClassNames();

struct SurfaceModelInfo {
  ClassifierKind kind = ClassifierKind::kCnn;
  SoiOptions soi;
  double bin_m = 0;
  std::string unit;
  std::vector<float> mean, stddev;  // empty when the classifier reads raw SOIs
  double unknown_threshold = 0.92;  // milliMap's value
  Json training = Json::object();
};

// Rows of the dataset's samples `indices` (all when empty), raw dB. std::invalid_argument when a
// sample's SOI is not the dataset's width.
FeatureMatrix SoiFeatures(const SoiDataset& data, const std::vector<size_t>& indices = {});

class SurfaceModel {
 public:
  SurfaceModel(SurfaceModelInfo info, std::unique_ptr<SurfaceClassifier> classifier);

  // Reads a model folder. InputError naming the file when the sidecar or the weights are
  // missing or do not fit each other.
  static SurfaceModel Load(const std::string& dir);
  // Writes model.json and the weights, each atomically (the folder is created).
  void Save(const std::string& dir) const;

  // Class probabilities of raw SOIs, rows x 4.
  std::vector<float> Probabilities(const FeatureMatrix& raw) const;
  // Per row: the most probable class index, or kUnknownLabel when its probability is under
  // the unknown threshold.
  std::vector<int> Decide(const std::vector<float>& probabilities) const;

  // InputError naming `what` when `data` was cut with another SOI width or from profiles of
  // another bin size than the model's.
  void CheckCompatible(const SoiDataset& data, const std::string& what) const;

  const SurfaceModelInfo& info() const { return info_; }
  SurfaceModelInfo& info() { return info_; }
  const SurfaceClassifier& classifier() const { return *classifier_; }

 private:
  FeatureMatrix Standardise(const FeatureMatrix& raw) const;

  SurfaceModelInfo info_;
  std::unique_ptr<SurfaceClassifier> classifier_;
};

// Per-bin mean and standard deviation (floored at 1e-3 dB) of `x`'s columns.
void FitStandardiser(const FeatureMatrix& x, std::vector<float>* mean, std::vector<float>* stddev);
// (x - mean) / std per column.
FeatureMatrix ApplyStandardiser(const FeatureMatrix& x, const std::vector<float>& mean,
                                const std::vector<float>& stddev);

}  // namespace millimap::models
