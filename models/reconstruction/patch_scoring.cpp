#include "models/reconstruction/patch_scoring.h"

#include <algorithm>

#include "mapping/metrics.h"
#include "models/reconstruction/map_encoding.h"
#include "sim/core/error.h"

namespace millimap::models {
namespace {

cv::Mat StatesOfPixels(const cv::Mat& pixels) {
  cv::Mat states(pixels.size(), CV_8UC1);
  for (int r = 0; r < pixels.rows; ++r) {
    const uint8_t* in = pixels.ptr<uint8_t>(r);
    uint8_t* out = states.ptr<uint8_t>(r);
    for (int c = 0; c < pixels.cols; ++c) out[c] = static_cast<uint8_t>(ClassifyPixel(in[c]));
  }
  return states;
}

}  // namespace

std::vector<cv::Mat> DecodeBatch(const torch::Tensor& output) {
  const torch::Tensor maps = output.detach().to(torch::kFloat32).contiguous();
  TORCH_CHECK(maps.dim() == 4 && maps.size(1) == 1, "DecodeBatch expects [N, 1, P, P]");
  const int rows = static_cast<int>(maps.size(2)), cols = static_cast<int>(maps.size(3));
  std::vector<cv::Mat> patches;
  for (int64_t i = 0; i < maps.size(0); ++i) {
    const cv::Mat values(rows, cols, CV_32FC1, maps[i][0].data_ptr<float>());
    patches.push_back(DecodeMapPixels(values));
  }
  return patches;
}

std::vector<cv::Mat> GenerateMaps(Generator& generator, const torch::Tensor& input, int batch) {
  c10::InferenceMode inference;
  std::vector<cv::Mat> maps;
  for (int64_t start = 0; start < input.size(0); start += batch) {
    const int64_t n = std::min<int64_t>(batch, input.size(0) - start);
    torch::Tensor part = input.narrow(0, start, n);
    // libtorch 1.13 runs a batch of one small input through its native conv instead of oneDNN
    // (ConvParams::use_mkldnn: batch 1, kernel of 3 or less, under 20,480 values: the residual
    // blocks' 128 x 8 x 8), 20 times slower here. A lone patch goes through beside a copy of
    // itself; every layer works per patch (instance norm, no batch statistics).
    if (n == 1) part = part.repeat({2, 1, 1, 1});
    const std::vector<cv::Mat> decoded = DecodeBatch(generator.forward(part).narrow(0, 0, n));
    maps.insert(maps.end(), decoded.begin(), decoded.end());
  }
  return maps;
}

PatchScores ScorePatches(const std::vector<cv::Mat>& predicted,
                         const std::vector<cv::Mat>& target) {
  RequireInput(predicted.size() == target.size(), "ScorePatches", "expected one target per patch");
  PatchScores scores;
  int64_t intersection = 0, union_count = 0;
  double iou_sum = 0;
  for (size_t i = 0; i < predicted.size(); ++i) {
    const mapping::MapMetrics m =
        mapping::CompareStates(StatesOfPixels(predicted[i]), StatesOfPixels(target[i]), 0.1);
    intersection += m.occupied_intersection;
    union_count += m.predicted_occupied + m.truth_occupied - m.occupied_intersection;
    iou_sum += m.iou_occupied;
  }
  scores.patches = static_cast<int64_t>(predicted.size());
  scores.pooled_iou = union_count > 0 ? static_cast<double>(intersection) / union_count : 1.0;
  scores.mean_patch_iou = scores.patches > 0 ? iou_sum / scores.patches : 0.0;
  return scores;
}

std::vector<int64_t> EvenlySpaced(int64_t n, int64_t count) {
  if (count <= 0 || count > n) count = n;
  std::vector<int64_t> indices;
  for (int64_t i = 0; i < count; ++i) indices.push_back(i * n / count);
  return indices;
}

PatchScores ScoreGenerator(Generator& generator, int input_channels, const PatchSplit& split,
                           const std::vector<int64_t>& indices, bool truth_target) {
  if (indices.empty()) return {};
  const std::vector<cv::Mat> predicted =
      GenerateMaps(generator, InputBatch(split, indices, input_channels), 64);
  const torch::Tensor pixels = (truth_target ? split.truth : split.lidar)
                                   .index_select(0, torch::tensor(indices, torch::kInt64))
                                   .contiguous();
  std::vector<cv::Mat> target;
  const int size = static_cast<int>(pixels.size(2));
  for (int64_t i = 0; i < pixels.size(0); ++i) {
    target.push_back(cv::Mat(size, size, CV_8UC1, pixels[i][0].data_ptr<uint8_t>()).clone());
  }
  return ScorePatches(predicted, target);
}

}  // namespace millimap::models
