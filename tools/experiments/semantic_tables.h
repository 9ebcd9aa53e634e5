#pragma once
// The tables of the surface-classification experiment (tools/experiments/semantic_experiment.h):
// each classifier's accuracy, macro-F1 and out-of-set figures beside the paper's, the CNN's
// confusion matrices, and the datasets' sizes, as CSV and Markdown.

#include <map>
#include <string>
#include <vector>

#include "models/features/classification_report.h"
#include "models/features/soi_dataset.h"
#include "models/semantic/surface_classifier.h"
#include "models/semantic/surface_evaluation.h"
#include "sim/core/json.h"

namespace millimap::experiments {

// milliMap's table (Lu et al., MobiSys 2020, section 7): accuracy on building A's unseen floor
// and on the unseen building B.
struct PaperSurfaceFigure {
  double floor, building;
};
const std::map<models::ClassifierKind, PaperSurfaceFigure>& PaperSurfaceAccuracy();

// One classifier evaluated on one split ("cross_floor" or "cross_building").
struct ClassifierRow {
  models::ClassifierKind kind;
  std::string split;
  models::SurfaceEvaluation evaluation;
  std::string name;   // in the tables; empty: the kind's ("cnn_oe": the CNN with exposure)
  bool paper = true;  // the paper has this row (trained as the paper trains it)
  std::string Name() const { return name.empty() ? models::ToString(kind) : name; }
};

// datasets.csv's line of a split: name, SOIs, stops, then the count of each class.
std::string DatasetCsvRow(const std::string& split, const SoiDataset& data);

// The confusion matrix [truth][predicted] with its unknown column, as CSV and as a Markdown
// table of the known predictions.
std::string ConfusionCsv(const ClassificationReport& report);
std::string ConfusionMarkdown(const ClassificationReport& report);

// "12.5 %".
std::string Percent(double fraction);

struct ClassifierTables {
  std::string csv;          // table.csv: one line per classifier and split, the paper's beside
  std::string accuracy_md;  // accuracy and macro-F1 per sample and per stop, cross-floor and
                            // cross-building, the paper's
  std::string unknown_md;   // per split: known called unknown, out-of-set detected and AUROC,
                            // per sample and per stop; stops detected at 5 % rejected
  Json results;             // [{classifier, split, evaluation}]
};

// The tables of `rows`, which come in pairs: a classifier's cross-floor row, then its
// cross-building row. std::invalid_argument otherwise.
ClassifierTables TabulateClassifiers(const std::vector<ClassifierRow>& rows);

}  // namespace millimap::experiments
