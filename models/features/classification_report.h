#pragma once
// How well a classifier did: the confusion matrix, accuracy, per-class precision, recall and F1,
// and their macro average (walls dominate survey sets, so accuracy alone flatters a classifier
// that calls everything a wall). Predictions may be "unknown" (kUnknownLabel: the top
// probability fell under the out-of-set threshold); they count as wrong for known classes.

#include <string>
#include <vector>

#include "sim/core/json.h"

namespace millimap {

constexpr int kUnknownLabel = -1;

struct ClassificationReport {
  std::vector<std::string> class_names;      // K known classes
  std::vector<std::vector<long>> confusion;  // [truth][predicted]; column K = unknown
  long samples = 0;
  double accuracy = 0;                        // correct / samples
  std::vector<double> precision, recall, f1;  // per class; recall 0 for an absent class
  double macro_f1 = 0;                        // mean F1 over the classes present in the truth
  long unknown = 0;                           // predictions of kUnknownLabel

  Json ToJson() const;
  // A fixed-width table for people: accuracy, macro-F1, per-class rows and the matrix.
  std::string ToText() const;
};

// truth[i] in [0, K); predicted[i] in [0, K) or kUnknownLabel. std::invalid_argument on a size
// mismatch or a label out of range.
ClassificationReport MakeReport(const std::vector<int>& truth, const std::vector<int>& predicted,
                                const std::vector<std::string>& class_names);

}  // namespace millimap
