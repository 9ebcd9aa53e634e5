#pragma once
// Training a surface classifier: model selection by K-fold cross-validation grouped by stop
// (models/features/grouped_folds.h), or with folds given per run (one building a fold: how a
// model does on a building it never saw), then the chosen candidate retrained on every sample.
//
//  1. Samples: the dataset's SOIs of the known classes (wall, door, glass, lift). "Other"
//     (out-of-set objects) is not trained on, unless `outlier_exposure` is set: then every
//     out-of-set sample of the dataset joins each fold's training set and the final model's as
//     an outlier (kOutlierLabel; Hendrycks et al., ICLR 2019), for the classifiers that learn
//     from them (the CNN). Choose which kinds are in the dataset (FilterSamples) to keep others
//     for the test. Each known class needs at least `folds` stops.
//  2. Standardisation per SOI bin from the training rows of each fold (and of all rows for the
//     final model), so no validation statistic leaks into training.
//  3. Every candidate of the grid is trained on K-1 folds and predicts the held-out one; its
//     score is the macro-F1 of the out-of-fold predictions (accuracy as the tie-break: walls
//     dominate). The best candidate is retrained on all samples.
//  4. The out-of-set threshold is checked on the chosen candidate's out-of-fold probabilities:
//     the share of known samples whose top probability falls under it (they would be called
//     "unknown": false negatives).
// Deterministic for a seed: fold f of candidate c trains with seed + 1000 c + f.

#include <cstdint>
#include <string>
#include <vector>

#include "models/features/classification_report.h"
#include "models/features/soi_dataset.h"
#include "models/semantic/surface_model.h"

namespace millimap::models {

struct SurfaceTrainingOptions {
  ClassifierKind kind = ClassifierKind::kCnn;
  int folds = 5;
  uint64_t seed = 1;
  bool quick = false;               // the quick hyperparameter grid (surface_classifier.h)
  double unknown_threshold = 0.92;  // milliMap's
  bool outlier_exposure = false;    // train on the dataset's out-of-set samples as outliers
  // The fold of each of the dataset's runs (SoiDataset::runs), for folds by building (every
  // run of one building in one fold); empty: folds grouped by stop and stratified by class.
  std::vector<int> fold_of_run;
  std::vector<Json> grid;           // candidates; empty: HyperparameterGrid(kind, quick)

  bool IsValid(std::string* error) const;
};

struct CandidateScore {
  Json hyperparameters;
  double accuracy = 0;
  double macro_f1 = 0;
};

struct SurfaceTrainingResult {
  SurfaceModel model;
  std::vector<CandidateScore> candidates;
  int chosen = 0;
  ClassificationReport validation;     // the chosen candidate's out-of-fold argmax predictions
  double validation_unknown_rate = 0;  // known out-of-fold samples under the threshold
  size_t out_of_set_samples = 0;       // "other" SOIs in the dataset, left out
};

// InputError for invalid options, a known class without samples ("an empty class") or with
// fewer stops than folds.
SurfaceTrainingResult TrainSurfaceModel(const SoiDataset& data,
                                        const SurfaceTrainingOptions& options);

// The same classifier and hyperparameters trained on all of `data`'s known samples, without
// selection (the SOI-width sweep of `experiment semantic`).
SurfaceModel TrainFixedSurfaceModel(const SoiDataset& data, ClassifierKind kind,
                                    const Json& hyperparameters, uint64_t seed,
                                    double unknown_threshold, bool outlier_exposure = false);

}  // namespace millimap::models
