#pragma once
// A survey stop classified from all of its profiles (milliMap records about 30 of one surface
// from jittered poses): the mean of its samples' class probabilities (soft voting), whose
// largest value is the stop's confidence. Profiles that disagree pull that mean down, so a
// stop's spread shows in its confidence, which the out-of-set test reads. Torch-free header.

#include <cstddef>
#include <vector>

#include "models/features/soi_dataset.h"

namespace millimap::models {

struct StopProbabilities {
  int stop = 0;              // SoiSample::group
  std::vector<size_t> rows;  // its samples, indices into the dataset, in order
  std::vector<double> mean;  // k class probabilities
  size_t best = 0;           // argmax of mean
  double confidence = 0;     // mean[best]
};

// One entry per stop of `data`, by stop number; `probabilities` is samples x k row-major.
std::vector<StopProbabilities> CombineStops(const SoiDataset& data,
                                            const std::vector<float>& probabilities, size_t k);

}  // namespace millimap::models
