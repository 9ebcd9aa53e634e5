#include "models/features/grouped_folds.h"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>

#include "sim/core/random.h"

namespace millimap {

std::vector<int> GroupedFolds(const std::vector<int>& group_of_sample,
                              const std::vector<int>& label_of_sample, int k, uint64_t seed) {
  if (k < 2) throw std::invalid_argument("GroupedFolds: expected k >= 2");
  if (group_of_sample.size() != label_of_sample.size()) {
    throw std::invalid_argument("GroupedFolds: one label per sample expected");
  }
  std::map<int, int> label_of_group;
  for (size_t i = 0; i < group_of_sample.size(); ++i) {
    const auto [it, inserted] = label_of_group.emplace(group_of_sample[i], label_of_sample[i]);
    if (!inserted && it->second != label_of_sample[i]) {
      throw std::invalid_argument("GroupedFolds: group " + std::to_string(group_of_sample[i]) +
                                  " has two labels");
    }
  }
  std::map<int, std::vector<int>> groups_of_label;  // groups in increasing order
  for (const auto& [group, label] : label_of_group) groups_of_label[label].push_back(group);
  std::map<int, int> fold_of_group;
  int next = 0;  // the fold the next class starts dealing at, so small classes spread out
  for (auto& [label, groups] : groups_of_label) {
    Random random(seed, static_cast<uint64_t>(label));
    for (size_t i = groups.size(); i > 1; --i) {  // Fisher-Yates
      const int j = random.UniformInt(0, static_cast<int>(i) - 1);
      std::swap(groups[i - 1], groups[static_cast<size_t>(j)]);
    }
    for (int group : groups) {
      fold_of_group[group] = next;
      next = (next + 1) % k;
    }
  }
  std::vector<int> folds(group_of_sample.size());
  for (size_t i = 0; i < folds.size(); ++i) folds[i] = fold_of_group[group_of_sample[i]];
  return folds;
}

}  // namespace millimap
