#pragma once
// A generator's output read back as maps and scored patch by patch against a target (torch
// API): validation during training and the experiments' per-patch IoU.

#include <torch/torch.h>

#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

#include "models/reconstruction/generator.h"
#include "models/reconstruction/patch_dataset.h"

namespace millimap::models {

// map_saver pixel patches (CV_8UC1) of a generator output [N, 1, P, P] (map_encoding.h).
std::vector<cv::Mat> DecodeBatch(const torch::Tensor& output);

// The generator's maps of `input` [N, C, P, P] (encoded), `batch` patches at a time, in
// inference mode; a lone patch comes out as it would in a batch.
std::vector<cv::Mat> GenerateMaps(Generator& generator, const torch::Tensor& input, int batch);

struct PatchScores {
  double pooled_iou = 0;      // occupied IoU over all the patches' cells together
  double mean_patch_iou = 0;  // the mean of the patches' occupied IoUs (milliMap's figure)
  int64_t patches = 0;
};

// Occupied IoU of predicted against target patches (map_saver pixels; target-unknown cells
// excluded, mapping/metrics.h).
PatchScores ScorePatches(const std::vector<cv::Mat>& predicted, const std::vector<cv::Mat>& target);

// `count` indices spread evenly over [0, n) (all of them when count is 0 or at least n).
std::vector<int64_t> EvenlySpaced(int64_t n, int64_t count);

// The generator, of `input_channels` input planes, on the pairs `indices` of `split`, scored
// against the lidar or truth target.
PatchScores ScoreGenerator(Generator& generator, int input_channels, const PatchSplit& split,
                           const std::vector<int64_t>& indices, bool truth_target);

}  // namespace millimap::models
