#include "mapping/dataset/dataset_layout.h"

#include <filesystem>
#include <optional>

#include "mapping/radarhd/radarhd_names.h"
#include "sim/core/error.h"

namespace millimap::mapping {
namespace fs = std::filesystem;

const char* ToString(DatasetLayout layout) {
  return layout == DatasetLayout::kPix2pixHD ? "pix2pixHD" : "RadarHD";
}

DatasetLayout DetectDatasetLayout(const std::string& dir) {
  const fs::path root(dir);
  std::error_code error;
  auto has = [&](const fs::path& sub) { return fs::is_directory(root / sub, error); };
  if (has("train_A") || has("test_A")) return DatasetLayout::kPix2pixHD;
  if (has(fs::path("train") / "radar") || has(fs::path("test") / "radar")) {
    return DatasetLayout::kRadarHD;
  }
  ThrowInputError(dir, fs::is_directory(root, error)
                           ? "not a dataset: neither pix2pixHD folders (train_A/, test_A/) nor "
                             "RadarHD ones (train/radar/, test/radar/)"
                           : "no such dataset folder");
}

PairImagePaths PairImages(const std::string& dir, DatasetLayout layout, const ManifestRow& row) {
  const fs::path root(dir);
  if (layout == DatasetLayout::kPix2pixHD) {
    return {(root / (row.split + "_A") / row.file).string(),
            (root / (row.split + "_B") / row.file).string(),
            (root / (row.split + "_truth") / row.file).string()};
  }
  const std::optional<RadarhdFrameName> name = ParseRadarhdFileName(row.file);
  RequireInput(name && name->kind == 'R', (root / kManifestFile).string(),
               "'" + row.file + "': expected a radar image name R_<trajectory>_<i>.png");
  const fs::path split = root / row.split;
  return {(split / "radar" / row.file).string(),
          (split / "lidar" / RadarhdFileName('L', name->trajectory, name->index)).string(), ""};
}

}  // namespace millimap::mapping
