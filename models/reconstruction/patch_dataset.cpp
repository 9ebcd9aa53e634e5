#include "models/reconstruction/patch_dataset.h"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "mapping/dataset/dataset_split.h"
#include "mapping/dataset/manifest.h"
#include "sim/core/error.h"
#include "sim/core/image_io.h"
#include "sim/core/parallel_for.h"
#include "sim/core/ros_map.h"

namespace millimap::models {
namespace {
namespace fs = std::filesystem;

std::set<std::string> PngNames(const fs::path& dir) {
  std::set<std::string> names;
  if (!fs::is_directory(dir)) return names;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    // Hidden files are a writer's temporaries (mapping/dataset/dataset_writer.h).
    if (entry.path().extension() == ".png" && name.front() != '.') names.insert(name);
  }
  return names;
}

// Every A has its B and the other way round.
void CheckPartners(const fs::path& root, const std::string& split) {
  const fs::path a_dir = root / (split + "_A"), b_dir = root / (split + "_B");
  const std::set<std::string> a = PngNames(a_dir), b = PngNames(b_dir);
  for (const std::string& name : a) {
    RequireInput(b.count(name) == 1, (b_dir / name).string(),
                 "missing: " + (a_dir / name).string() + " has no target image");
  }
  for (const std::string& name : b) {
    RequireInput(a.count(name) == 1, (a_dir / name).string(),
                 "missing: " + (b_dir / name).string() + " has no input image");
  }
}

cv::Mat ReadPatch(const fs::path& path, int channels, int size) {
  RequireInput(fs::is_regular_file(path), path.string(), "missing (listed in manifest.csv)");
  const cv::Mat image = ReadImage(path.string());
  RequireInput(image.channels() == channels, path.string(),
               channels == 3 ? "expected an RGB image (R radar, G trajectory, B radar hits)"
                             : "expected a grey image");
  RequireInput(image.rows == size && image.cols == size, path.string(),
               "expected " + std::to_string(size) + " x " + std::to_string(size) + " px, got " +
                   std::to_string(image.cols) + " x " + std::to_string(image.rows));
  return image;
}

void CopyPlane(const cv::Mat& plane, uint8_t* out) {
  for (int r = 0; r < plane.rows; ++r) {
    std::memcpy(out + static_cast<size_t>(r) * plane.cols, plane.ptr<uint8_t>(r), plane.cols);
  }
}

PatchSplit LoadSplit(const fs::path& root, const std::string& split,
                     const std::vector<std::string>& files, int size, bool with_truth,
                     int threads) {
  PatchSplit out;
  out.files = files;
  const int64_t n = static_cast<int64_t>(files.size());
  out.input = torch::empty({n, kInputPlanes, size, size}, torch::kUInt8);
  out.lidar = torch::empty({n, 1, size, size}, torch::kUInt8);
  if (with_truth) out.truth = torch::empty({n, 1, size, size}, torch::kUInt8);
  const size_t plane = static_cast<size_t>(size) * size;
  uint8_t* input = out.input.data_ptr<uint8_t>();
  uint8_t* lidar = out.lidar.data_ptr<uint8_t>();
  uint8_t* truth = with_truth ? out.truth.data_ptr<uint8_t>() : nullptr;
  ParallelFor(0, files.size(), threads, [&](size_t i) {
    std::vector<cv::Mat> bgr;
    cv::split(ReadPatch(root / (split + "_A") / files[i], 3, size), bgr);
    uint8_t* planes = input + kInputPlanes * i * plane;
    CopyPlane(bgr[2], planes);              // R: radar
    CopyPlane(bgr[1], planes + plane);      // G: trajectory
    CopyPlane(bgr[0], planes + 2 * plane);  // B: radar hits
    CopyPlane(ReadPatch(root / (split + "_B") / files[i], 1, size), lidar + i * plane);
    if (truth != nullptr) {
      CopyPlane(ReadPatch(root / (split + "_truth") / files[i], 1, size), truth + i * plane);
    }
  });
  return out;
}

torch::Tensor Gather(const torch::Tensor& pixels, const std::vector<int64_t>& indices) {
  const torch::Tensor index =
      torch::from_blob(const_cast<int64_t*>(indices.data()),
                       {static_cast<int64_t>(indices.size())}, torch::kInt64);
  return EncodeMaps(pixels.index_select(0, index));
}

}  // namespace

PatchDataset LoadPatchDataset(const std::string& dir, int patch_size, bool with_truth,
                              int threads) {
  const fs::path root(dir);
  RequireInput(fs::is_directory(root), dir, "expected a dataset directory (millimap dataset)");
  const fs::path manifest = root / mapping::kManifestFile;
  RequireInput(fs::is_regular_file(manifest), dir,
               "no manifest.csv: not a complete dataset (an unfinished or unmerged one?)");
  std::vector<std::string> train, test;
  for (const mapping::ManifestRow& row : mapping::ReadManifest(manifest.string())) {
    (row.split == "train" ? train : test).push_back(row.file);
  }
  RequireInput(!train.empty(), manifest.string(), "no pairs in the train split");
  CheckPartners(root, "train");
  CheckPartners(root, "test");
  PatchDataset dataset;
  dataset.dir = dir;
  dataset.patch_size = patch_size;
  dataset.manifest_fnv1a = mapping::StableHashOfFile(manifest.string());
  dataset.train = LoadSplit(root, "train", train, patch_size, with_truth, threads);
  dataset.test = LoadSplit(root, "test", test, patch_size, with_truth, threads);
  return dataset;
}

PatchDataset RandomPatchDataset(int pairs, int patch_size) {
  const auto levels = torch::tensor({kFreePixel, kOccupiedPixel, kUnknownPixel}, torch::kUInt8);
  const auto random_maps = [&](int64_t channels) {
    return levels.index(
        {torch::randint(0, 3, {pairs, channels, patch_size, patch_size}, torch::kInt64)});
  };
  PatchDataset dataset;
  dataset.dir = "(random pairs in memory)";
  dataset.patch_size = patch_size;
  dataset.manifest_fnv1a = "0000000000000000";
  for (int i = 0; i < pairs; ++i) dataset.train.files.push_back(std::to_string(i) + ".png");
  dataset.train.input = random_maps(kInputPlanes);
  dataset.train.input.select(1, 1).zero_();
  dataset.train.input.select(1, 1).select(1, patch_size / 2).fill_(255);
  dataset.train.input.select(1, 2).zero_();
  dataset.train.lidar = random_maps(1);
  dataset.train.truth = random_maps(1);
  return dataset;
}

torch::Tensor EncodeMaps(const torch::Tensor& pixels) {
  return pixels.to(torch::kFloat32).div(127.5).sub(1.0);
}

torch::Tensor InputBatch(const PatchSplit& split, const std::vector<int64_t>& indices,
                         int channels) {
  RequireInput(channels >= 1 && channels <= kInputPlanes, "InputBatch",
               "expected 1 to " + std::to_string(kInputPlanes) + " input channels, got " +
                   std::to_string(channels));
  return Gather(split.input.narrow(1, 0, channels), indices);
}

torch::Tensor TargetBatch(const PatchSplit& split, const std::vector<int64_t>& indices,
                          bool truth) {
  TORCH_CHECK(!truth || split.truth.defined(), "TargetBatch: the truth was not loaded");
  return Gather(truth ? split.truth : split.lidar, indices);
}

}  // namespace millimap::models
