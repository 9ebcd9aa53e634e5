#include "models/semantic/surface_training.h"

#include <algorithm>
#include <set>

#include "models/features/grouped_folds.h"
#include "sim/core/error.h"

namespace millimap::models {
namespace {

struct KnownRows {
  std::vector<size_t> index;  // into data.samples
  std::vector<int> label;     // KnownClassIndex
  std::vector<int> group;
  std::vector<size_t> outliers;  // out-of-set samples, into data.samples
};

KnownRows SelectKnown(const SoiDataset& data, size_t* out_of_set) {
  KnownRows rows;
  *out_of_set = 0;
  for (size_t i = 0; i < data.samples.size(); ++i) {
    const int label = KnownClassIndex(data.samples[i].label);
    if (label < 0) {
      ++*out_of_set;
      rows.outliers.push_back(i);
      continue;
    }
    rows.index.push_back(i);
    rows.label.push_back(label);
    rows.group.push_back(data.samples[i].group);
  }
  return rows;
}

// A model of `kind` trained on `rows` of `data`, and on its `outliers` where the classifier
// learns from them (outlier exposure). The standardiser sees the known rows only.
SurfaceModel Fit(const SoiDataset& data, const std::vector<size_t>& rows,
                 const std::vector<int>& labels, const std::vector<size_t>& outliers,
                 ClassifierKind kind, const Json& hyper, uint64_t seed, double threshold) {
  SurfaceModelInfo info;
  info.kind = kind;
  info.soi = data.options;
  info.bin_m = data.bin_m;
  info.unit = data.unit;
  info.unknown_threshold = threshold;
  auto classifier = MakeClassifier(kind, hyper);
  FeatureMatrix x = SoiFeatures(data, rows);
  if (classifier->standardised()) FitStandardiser(x, &info.mean, &info.stddev);
  std::vector<int> all_labels = labels;
  if (classifier->uses_outliers() && !outliers.empty()) {
    const FeatureMatrix o = SoiFeatures(data, outliers);
    x.values.insert(x.values.end(), o.values.begin(), o.values.end());
    x.rows += o.rows;
    all_labels.insert(all_labels.end(), outliers.size(), kOutlierLabel);
  }
  if (classifier->standardised()) x = ApplyStandardiser(x, info.mean, info.stddev);
  classifier->Train(x, all_labels, static_cast<int>(KnownSurfaceClasses().size()), seed);
  return SurfaceModel(std::move(info), std::move(classifier));
}

void RequireClasses(const KnownRows& rows, int folds) {
  const auto names = KnownClassNames();
  for (size_t c = 0; c < names.size(); ++c) {
    std::set<int> stops;
    for (size_t i = 0; i < rows.label.size(); ++i) {
      if (rows.label[i] == static_cast<int>(c)) stops.insert(rows.group[i]);
    }
    if (stops.empty()) {
      throw InputError("class '" + names[c] +
                       "': no samples in the training runs (every "
                       "class needs surveyed stops)");
    }
    if (static_cast<int>(stops.size()) < folds) {
      throw InputError("class '" + names[c] + "': " + std::to_string(stops.size()) +
                       " stops in the training runs, cross-validation needs at least " +
                       std::to_string(folds) + " (one per fold; survey more, or --folds)");
    }
  }
}

}  // namespace

bool SurfaceTrainingOptions::IsValid(std::string* error) const {
  if (folds < 2 || folds > 20) {
    if (error != nullptr) *error = "--folds: expected 2 to 20";
    return false;
  }
  for (int f : fold_of_run) {
    if (f < 0 || f >= folds) {
      if (error != nullptr) *error = "fold of a run: expected 0 to folds - 1";
      return false;
    }
  }
  if (!(unknown_threshold >= 0 && unknown_threshold <= 1)) {
    if (error != nullptr) *error = "--unknown-threshold: expected a probability in [0, 1]";
    return false;
  }
  return true;
}

SurfaceTrainingResult TrainSurfaceModel(const SoiDataset& data,
                                        const SurfaceTrainingOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw InputError(error);
  size_t out_of_set = 0;
  const KnownRows rows = SelectKnown(data, &out_of_set);
  RequireClasses(rows, options.folds);
  const std::vector<Json> grid =
      options.grid.empty() ? HyperparameterGrid(options.kind, options.quick) : options.grid;
  std::vector<int> fold;
  if (options.fold_of_run.empty()) {
    fold = GroupedFolds(rows.group, rows.label, options.folds, options.seed);
  } else {
    for (size_t i : rows.index) {
      fold.push_back(options.fold_of_run.at(static_cast<size_t>(data.samples[i].run)));
    }
  }
  const size_t k = KnownSurfaceClasses().size();
  const std::vector<size_t> outliers =
      options.outlier_exposure ? rows.outliers : std::vector<size_t>{};

  std::vector<CandidateScore> scores;
  std::vector<std::vector<float>> oof_probabilities;
  for (size_t c = 0; c < grid.size(); ++c) {
    std::vector<float> probabilities(rows.index.size() * k, 0.0f);
    for (int f = 0; f < options.folds; ++f) {
      std::vector<size_t> train, held;
      std::vector<int> train_labels;
      std::vector<size_t> held_rows;
      for (size_t i = 0; i < rows.index.size(); ++i) {
        if (fold[i] == f) {
          held.push_back(rows.index[i]);
          held_rows.push_back(i);
        } else {
          train.push_back(rows.index[i]);
          train_labels.push_back(rows.label[i]);
        }
      }
      const SurfaceModel model =
          Fit(data, train, train_labels, outliers, options.kind, grid[c],
              options.seed + 1000 * c + static_cast<uint64_t>(f), options.unknown_threshold);
      const std::vector<float> p = model.Probabilities(SoiFeatures(data, held));
      for (size_t r = 0; r < held_rows.size(); ++r) {
        std::copy(p.begin() + r * k, p.begin() + (r + 1) * k,
                  probabilities.begin() + held_rows[r] * k);
      }
    }
    std::vector<int> predicted(rows.index.size());
    for (size_t i = 0; i < predicted.size(); ++i) {
      const float* p = probabilities.data() + i * k;
      predicted[i] = static_cast<int>(std::max_element(p, p + k) - p);
    }
    const ClassificationReport report = MakeReport(rows.label, predicted, KnownClassNames());
    scores.push_back({MakeClassifier(options.kind, grid[c])->Hyperparameters(), report.accuracy,
                      report.macro_f1});
    oof_probabilities.push_back(std::move(probabilities));
  }
  int chosen = 0;
  for (size_t c = 1; c < scores.size(); ++c) {
    const CandidateScore& a = scores[c];
    const CandidateScore& b = scores[static_cast<size_t>(chosen)];
    if (a.macro_f1 > b.macro_f1 || (a.macro_f1 == b.macro_f1 && a.accuracy > b.accuracy)) {
      chosen = static_cast<int>(c);
    }
  }

  SurfaceModel model =
      Fit(data, rows.index, rows.label, outliers, options.kind, grid[static_cast<size_t>(chosen)],
          options.seed, options.unknown_threshold);
  const std::vector<float>& oof = oof_probabilities[static_cast<size_t>(chosen)];
  std::vector<int> predicted(rows.index.size());
  size_t under = 0;
  for (size_t i = 0; i < predicted.size(); ++i) {
    const float* p = oof.data() + i * k;
    const size_t best = std::max_element(p, p + k) - p;
    predicted[i] = static_cast<int>(best);
    under += p[best] < options.unknown_threshold ? 1 : 0;
  }
  SurfaceTrainingResult result{std::move(model),
                               scores,
                               chosen,
                               MakeReport(rows.label, predicted, KnownClassNames()),
                               rows.index.empty() ? 0.0 : double(under) / rows.index.size(),
                               out_of_set};

  Json candidates = Json::array();
  for (const CandidateScore& s : scores) {
    candidates.push_back({{"hyperparameters", s.hyperparameters},
                          {"cv_accuracy", s.accuracy},
                          {"cv_macro_f1", s.macro_f1}});
  }
  Json counts = Json::object();
  const auto by_class = data.CountByClass();
  for (SemanticClass c : KnownSurfaceClasses()) counts[ToString(c)] = by_class[size_t(c)];
  result.model.info().training = {{"runs", data.runs},
                                  {"seed", options.seed},
                                  {"folds", options.folds},
                                  {"outlier_exposure", outliers.size()},
                                  {"samples", counts},
                                  {"stops", data.num_groups},
                                  {"candidates", candidates},
                                  {"chosen", chosen},
                                  {"cv_accuracy", result.validation.accuracy},
                                  {"cv_macro_f1", result.validation.macro_f1},
                                  {"cv_unknown_rate", result.validation_unknown_rate}};
  return result;
}

SurfaceModel TrainFixedSurfaceModel(const SoiDataset& data, ClassifierKind kind,
                                    const Json& hyperparameters, uint64_t seed,
                                    double unknown_threshold, bool outlier_exposure) {
  size_t out_of_set = 0;
  const KnownRows rows = SelectKnown(data, &out_of_set);
  RequireClasses(rows, 1);
  return Fit(data, rows.index, rows.label, outlier_exposure ? rows.outliers : std::vector<size_t>{},
             kind, hyperparameters, seed, unknown_threshold);
}

}  // namespace millimap::models
