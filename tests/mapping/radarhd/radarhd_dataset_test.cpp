// RadarHD's layout from small Recordings written with RecordingWriter, and its statistics.

#include "mapping/radarhd/radarhd_dataset.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "mapping/dataset/manifest.h"
#include "mapping/radarhd/radarhd_statistics.h"
#include "sim/core/image_io.h"
#include "tests/support/input_error.h"
#include "tests/support/radarhd_run.h"
#include "tests/support/test_folder.h"

namespace millimap::mapping {
namespace {

namespace fs = std::filesystem;

int LitRow(const cv::Mat& image) {
  for (int r = 0; r < image.rows; ++r) {
    for (int c = 0; c < image.cols; ++c) {
      if (image.at<uint8_t>(r, c) > 0) return r;
    }
  }
  return -1;
}

TEST(RadarhdDataset, EachLidarScanIsPairedWithTheNearestRadarImage) {
  const std::string root = testing::TestFolder();
  const std::string a = testing::WriteRadarhdRun(root + "/run_a");
  const std::string b = testing::WriteRadarhdRun(root + "/run_b");
  RadarhdDatasetOptions options;
  options.split = "auto";
  options.test_fraction = 0.5;
  options.first_trajectory = 7;
  const std::string out = root + "/ds";
  const RadarhdDatasetResult result = WriteRadarhdDataset({a, b}, out, options, ShardSpec{});
  EXPECT_EQ(result.runs, 2u);
  EXPECT_EQ(result.train_pairs, 3u);
  EXPECT_EQ(result.test_pairs, 3u);  // one run of two in the test split
  EXPECT_EQ(result.written, 6u);
  ASSERT_TRUE(result.complete);
  const bool a_is_test = fs::exists(out + "/test/radar/R_7_0.png");
  const std::string a_split = a_is_test ? "test" : "train";
  const std::string b_split = a_is_test ? "train" : "test";
  for (int i = 0; i < 3; ++i) {
    const cv::Mat r = ReadImage(out + "/" + a_split + "/radar/R_7_" + std::to_string(i) + ".png");
    EXPECT_EQ(LitRow(r), 10 + 2 * i) << i;  // images 0, 2, 4
    const cv::Mat l = ReadImage(out + "/" + a_split + "/lidar/L_7_" + std::to_string(i) + ".png");
    EXPECT_EQ(l.rows, 256);
    EXPECT_EQ(l.cols, 512);
    EXPECT_EQ(LitRow(l), 24);  // 1 m: ceil(1 / (10.8 / 255)) = ceil(23.6)
    EXPECT_TRUE(fs::exists(out + "/" + b_split + "/lidar/L_8_" + std::to_string(i) + ".png"));
  }
  const std::vector<ManifestRow> rows = ReadManifest(out + "/" + kManifestFile);
  ASSERT_EQ(rows.size(), 6u);
  EXPECT_EQ(rows[1].file, "R_7_1.png");
  EXPECT_EQ(rows[1].split, a_split);
  EXPECT_NEAR(rows[1].pose_x, 1.0, 1e-9);  // image 2 at t = 0.1 s: the truth's x = 10 t
  EXPECT_EQ(rows[3].file, "R_8_0.png");
}

TEST(RadarhdDataset, ShardsWriteTheWholeSetBetweenThemAndARerunWritesNothing) {
  const std::string root = testing::TestFolder();
  const std::string a = testing::WriteRadarhdRun(root + "/run_a");
  RadarhdDatasetOptions options;
  options.split = "train";
  const std::string out = root + "/ds";
  const RadarhdDatasetResult one =
      WriteRadarhdDataset({a}, out, options, ParseShardSpec("1/2", "--shard"));
  EXPECT_EQ(one.train_pairs, 2u);  // pairs 0 and 2
  EXPECT_FALSE(fs::exists(out + "/train/radar/R_1_1.png"));
  WriteRadarhdDataset({a}, out, options, ParseShardSpec("2/2", "--shard"));
  EXPECT_EQ(MergeShardManifests(out), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(fs::exists(out + "/train/radar/R_1_" + std::to_string(i) + ".png"));
  }
  EXPECT_EQ(WriteRadarhdDataset({a}, out, options, ShardSpec{}).written, 0u);
  // Stopped after one pair: incomplete, no manifest.
  const std::string part = root + "/part";
  options.stop_after_pairs = 1;
  const RadarhdDatasetResult partial = WriteRadarhdDataset({a}, part, options, ShardSpec{});
  EXPECT_FALSE(partial.complete);
  EXPECT_FALSE(fs::exists(part + "/" + kManifestFile));
}

TEST(RadarhdDataset, ARunWithoutImagesIsNamed) {
  const std::string root = testing::TestFolder();
  const std::string a = testing::WriteRadarhdRun(root + "/no_images", false);
  const std::string what = testing::InputErrorOf(
      [&] { WriteRadarhdDataset({a}, root + "/ds", RadarhdDatasetOptions{}, ShardSpec{}); });
  EXPECT_NE(what.find("no_images/recording.yaml"), std::string::npos) << what;
  EXPECT_NE(what.find("configs/radar/radarhd.yaml"), std::string::npos) << what;
}

// Two pairs by hand. Pair 1: radar cells (100, 32) = 40 and (150, 10) = 200; the lidar's points
// at row 101, columns 256 and 257 (azimuth 0.18 and 0.53 deg, both in radar column 32, the first
// radar azimuth at or above them: -90 + 32 * 180 / 63 = 1.43 deg). Precision: (100, 32) has a
// lidar point a row away, (150, 10) none: 1/2. Recall: both lidar points have (100, 32): 1.
// Pair 2: one radar cell (200, 5) = 100, no lidar point near it at (20, 256): precision 0,
// recall 0. Medians over the two pairs: 0.25 and 0.5.
TEST(RadarhdStatistics, FiguresOfTwoPairsByHand) {
  const std::string ds = testing::TestFolder();
  fs::create_directories(ds + "/train/radar");
  fs::create_directories(ds + "/train/lidar");
  cv::Mat r1(256, 64, CV_8UC1, cv::Scalar(0)), r2 = r1.clone();
  cv::Mat l1(256, 512, CV_8UC1, cv::Scalar(0)), l2 = l1.clone();
  r1.at<uint8_t>(100, 32) = 40;
  r1.at<uint8_t>(150, 10) = 200;
  l1.at<uint8_t>(101, 256) = 255;
  l1.at<uint8_t>(101, 257) = 255;
  r2.at<uint8_t>(200, 5) = 100;
  l2.at<uint8_t>(20, 256) = 255;
  WriteImage(ds + "/train/radar/R_1_0.png", r1);
  WriteImage(ds + "/train/lidar/L_1_0.png", l1);
  WriteImage(ds + "/train/radar/R_1_1.png", r2);
  WriteImage(ds + "/train/lidar/L_1_1.png", l2);
  const RadarhdStatistics s = MeasureRadarhdStatistics(ds, "train");
  EXPECT_EQ(s.pairs, 2u);
  EXPECT_DOUBLE_EQ(s.precision_median, 0.25);
  EXPECT_DOUBLE_EQ(s.recall_median, 0.5);
  EXPECT_DOUBLE_EQ(s.radar_lit_share.median, 1.5 / (256 * 64));
  EXPECT_DOUBLE_EQ(s.lidar_lit_share.median, 1.5 / (256 * 512));
  EXPECT_DOUBLE_EQ(s.radar_intensity.median, 100);  // of 40, 100, 200
  // Rows 100, 150, 200 at 4.24, 6.35 and 8.47 m: within 5.4 m 1/3, within 6.75 m 2/3.
  EXPECT_DOUBLE_EQ(s.radar_range_cdf[3], 1.0 / 3);
  EXPECT_DOUBLE_EQ(s.radar_range_cdf[4], 2.0 / 3);
  EXPECT_DOUBLE_EQ(s.radar_range_cdf[7], 1.0);
  // Lidar rows 20 (0.85 m) and 101 (4.28 m, twice): 1/3 within 1.35 m.
  EXPECT_DOUBLE_EQ(s.lidar_range_cdf[0], 1.0 / 3);
  EXPECT_NE(CompareRadarhdStatistics(s, RealRadarhdStatistics()).find("| 0.250 | 0.130 |"),
            std::string::npos);
}

}  // namespace
}  // namespace millimap::mapping
