#pragma once
// A `millimap dataset` folder in memory (layout: mapping/dataset/README.md), torch API: the
// pairs its manifest.csv lists, per split, as 8-bit tensors. Input: the A image's R (radar map),
// G (trajectory) and B (radar hits) channels; targets: the B image (lidar map) and truth.

#include <torch/torch.h>

#include <string>
#include <vector>

namespace millimap::models {

// The input planes a dataset holds: radar, trajectory, radar hits. A generator of two input
// channels reads the first two.
constexpr int kInputPlanes = 3;

struct PatchSplit {
  std::vector<std::string> files;  // pair names, in manifest order
  torch::Tensor input;             // uint8 [N, kInputPlanes, P, P]: radar, trajectory, hits
  torch::Tensor lidar;             // uint8 [N, 1, P, P]
  torch::Tensor truth;             // uint8 [N, 1, P, P]; undefined when not loaded
  int64_t size() const { return static_cast<int64_t>(files.size()); }
};

struct PatchDataset {
  std::string dir;
  int patch_size = 0;
  std::string manifest_fnv1a;  // 16 hex digits
  PatchSplit train, test;
};

// Loads `dir` with `threads` decoders. Throws InputError naming the file for: no manifest.csv;
// a pair whose A, B (or, with `with_truth`, truth) image is missing; an A or B image without
// its partner in the other folder; an image that is not `patch_size` px square, an A that is
// not RGB or a B or truth that is not grey; an empty train split.
PatchDataset LoadPatchDataset(const std::string& dir, int patch_size, bool with_truth,
                              int threads);

// `pairs` random train pairs in memory, for the speed benchmarks (conv timing does not depend
// on the values): each cell free, occupied or unknown from torch's generator, the trajectory a
// line across the middle; lidar and truth targets; no test split.
PatchDataset RandomPatchDataset(int pairs, int patch_size);

// Float tensors of the pairs `indices` of `split`, in [-1, 1] (map_encoding.h): the first
// `channels` input planes [n, channels, P, P] (InputError unless 1 to kInputPlanes) and the
// chosen target [n, 1, P, P].
torch::Tensor InputBatch(const PatchSplit& split, const std::vector<int64_t>& indices,
                         int channels);
torch::Tensor TargetBatch(const PatchSplit& split, const std::vector<int64_t>& indices,
                          bool truth);

// Encoded float tensor of 8-bit maps (any shape): p / 127.5 - 1.
torch::Tensor EncodeMaps(const torch::Tensor& pixels);

}  // namespace millimap::models
