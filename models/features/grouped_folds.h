#pragma once
// K-fold cross-validation split by group (a survey stop), so that no stop's near-duplicate
// profiles sit on both sides of a split. Stratified: each class's groups are shuffled with
// Random(seed, class) and dealt to the folds in turn, so every fold holds about 1/K of every
// class's stops. Deterministic for a seed.

#include <cstdint>
#include <vector>

namespace millimap {

// fold[i] in [0, k) for sample i, from the sample's group and its label (a group's samples
// must share one label; labels >= 0). InvalidArgument (std::invalid_argument) when k < 2 or a
// group has two labels.
std::vector<int> GroupedFolds(const std::vector<int>& group_of_sample,
                              const std::vector<int>& label_of_sample, int k, uint64_t seed);

}  // namespace millimap
