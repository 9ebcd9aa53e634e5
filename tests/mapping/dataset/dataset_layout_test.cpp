// The two dataset layouts told apart by their folders, and where a manifest row's images are.

#include "mapping/dataset/dataset_layout.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "tests/support/input_error.h"
#include "tests/support/test_folder.h"

namespace millimap::mapping {
namespace {
namespace fs = std::filesystem;

ManifestRow Row(const std::string& split, const std::string& file) {
  ManifestRow row;
  row.split = split;
  row.file = file;
  return row;
}

TEST(DatasetLayout, Pix2pixHDByItsAFolderAndTheRowsThreeImages) {
  const fs::path dir = testing::TestFolder();
  fs::create_directories(dir / "test_A");
  ASSERT_EQ(DetectDatasetLayout(dir.string()), DatasetLayout::kPix2pixHD);
  const PairImagePaths paths =
      PairImages(dir.string(), DatasetLayout::kPix2pixHD, Row("test", "run_t00003_a001.png"));
  EXPECT_EQ(paths.input, (dir / "test_A" / "run_t00003_a001.png").string());
  EXPECT_EQ(paths.target, (dir / "test_B" / "run_t00003_a001.png").string());
  EXPECT_EQ(paths.truth, (dir / "test_truth" / "run_t00003_a001.png").string());
  EXPECT_STREQ(ToString(DatasetLayout::kPix2pixHD), "pix2pixHD");
}

TEST(DatasetLayout, RadarHDByItsRadarFolderAndTheLabelOfTheSameFrame) {
  const fs::path dir = testing::TestFolder();
  fs::create_directories(dir / "train" / "radar");
  ASSERT_EQ(DetectDatasetLayout(dir.string()), DatasetLayout::kRadarHD);
  const PairImagePaths paths =
      PairImages(dir.string(), DatasetLayout::kRadarHD, Row("train", "R_12_345.png"));
  EXPECT_EQ(paths.input, (dir / "train" / "radar" / "R_12_345.png").string());
  EXPECT_EQ(paths.target, (dir / "train" / "lidar" / "L_12_345.png").string());
  EXPECT_TRUE(paths.truth.empty());
  const std::string error = testing::InputErrorOf(
      [&] { PairImages(dir.string(), DatasetLayout::kRadarHD, Row("train", "L_12_345.png")); });
  EXPECT_NE(error.find("manifest.csv: 'L_12_345.png': expected a radar image"), std::string::npos)
      << error;
}

TEST(DatasetLayout, AFolderOfNeitherLayoutIsAnErrorNamingIt) {
  const fs::path dir = testing::TestFolder();
  fs::create_directories(dir / "train");  // RadarHD's split folder without radar/
  EXPECT_EQ(testing::InputErrorOf([&] { DetectDatasetLayout(dir.string()); }),
            dir.string() +
                ": not a dataset: neither pix2pixHD folders (train_A/, test_A/) nor "
                "RadarHD ones (train/radar/, test/radar/)");
  EXPECT_EQ(testing::InputErrorOf([&] { DetectDatasetLayout((dir / "missing").string()); }),
            (dir / "missing").string() + ": no such dataset folder");
}

}  // namespace
}  // namespace millimap::mapping
