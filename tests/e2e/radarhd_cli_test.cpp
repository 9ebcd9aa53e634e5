// End to end through the command line, RadarHD's per-frame branch: a run simulated with the
// bundled RadarHD radar and lidar configs, its RadarHD-layout pairs and their statistics, a tiny
// upsampler trained on them, `upsample` and `evaluate --polar`; and the one-line errors of
// `upsample` for a bad image and a missing predecessor.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "sim/core/atomic_file.h"
#include "sim/core/image_io.h"
#include "tests/e2e/cli_runner.h"
#include "tests/support/test_folder.h"

namespace millimap {
namespace {
namespace fs = std::filesystem;

constexpr const char* kTinyConfig =
    "network: {history: 4, width: 4, levels: 2}\nbatch: 4\nepochs: 1\nthreads: 1\n"
    "validation_frames: 8\n";

std::string Configs(const std::string& name) {
  return std::string(MILLIMAP_SOURCE_DIR) + "/configs/" + name;
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

size_t Count(const std::string& dir, const std::string& prefix) {
  size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    n += e.path().filename().string().rfind(prefix, 0) == 0;
  }
  return n;
}

TEST(RadarhdCli, FromASimulatedRunToScoredUpsampledImages) {
  const std::string root = testing::TestFolder();
  testing::CliResult r = testing::RunMillimap(
      "-q scene generate --style office --floors 1 --seed 3 --out " + root + "/scene");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = testing::RunMillimap("-q simulate --scene " + root + "/scene/floor_0.yaml --radar " +
                           Configs("radar/radarhd.yaml") + " --lidar " +
                           Configs("lidar/radarhd.yaml") +
                           " --duration 2 --seed 1 --threads 2 --out " + root + "/run");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_EQ(Count(root + "/run/radar_images", "0"), 40u);  // 20 Hz over the 2 s
  r = testing::RunMillimap("-q dataset --format radarhd --split test --runs " + root +
                           "/run --out " + root + "/ds");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(Count(root + "/ds/test/radar", "R_1_"), 40u);
  EXPECT_EQ(Count(root + "/ds/test/lidar", "L_1_"), 40u);
  const cv::Mat label = ReadImage(root + "/ds/test/lidar/L_1_20.png");
  EXPECT_EQ(label.rows, 256);
  EXPECT_EQ(label.cols, 512);
  EXPECT_GT(cv::countNonZero(label), 100);  // walls in the OS0's slice
  const cv::Mat radar = ReadImage(root + "/ds/test/radar/R_1_20.png");
  EXPECT_EQ(radar.cols, 64);
  EXPECT_GT(cv::countNonZero(radar), 20);

  r = testing::RunMillimap("dataset --stats " + root + "/ds --stats-split test --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Json stats = testing::LastJsonObject(r.output);
  EXPECT_EQ(stats["simulated"]["pairs"].get<int>(), 40);
  EXPECT_GT(stats["simulated"]["radar_lit_share"]["median"].get<double>(), 0.0);
  EXPECT_EQ(stats["real"]["pairs"].get<int>(), 2279);

  // The same pairs as a training split: a tiny upsampler on them, then upsampled and scored.
  r = testing::RunMillimap("-q dataset --format radarhd --split train --runs " + root +
                           "/run --out " + root + "/train_ds");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  WriteFileAtomic(root + "/tiny.yaml", kTinyConfig);
  r = testing::RunMillimap("-q train --data " + root + "/train_ds --config " + root +
                           "/tiny.yaml --out " + root + "/model");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = testing::RunMillimap("-q upsample --model " + root + "/model --radar " + root +
                           "/ds/test/radar --out " + root + "/pred");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(Count(root + "/pred", "L_1_"), 36u);  // frames 4 .. 39 have 4 predecessors
  EXPECT_TRUE(fs::exists(root + "/pred/L_1_4.png"));
  EXPECT_FALSE(fs::exists(root + "/pred/L_1_3.png"));
  const cv::Mat predicted = ReadImage(root + "/pred/L_1_39.png");
  EXPECT_EQ(predicted.rows, 256);
  EXPECT_EQ(predicted.cols, 512);
  r = testing::RunMillimap("evaluate --polar " + root + "/pred --truth " + root +
                           "/ds/test/lidar --plot " + root + "/cdf.png --out " + root +
                           "/scores --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Json scores = testing::LastJsonObject(r.output);
  EXPECT_EQ(scores["frames_scored"].get<int>(), 36);
  EXPECT_EQ(scores["labels_without_prediction"].get<int>(), 4);
  EXPECT_GT(scores["chamfer_median_m"].get<double>(), 0.0);
  EXPECT_TRUE(fs::exists(root + "/cdf.png"));
  EXPECT_TRUE(fs::exists(root + "/scores/polar_cdf.png"));
  // The report shows them.
  r = testing::RunMillimap("-q report --upsampling " + root + "/scores --out " + root +
                           "/report");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string page = ReadText(root + "/report/index.html");
  EXPECT_NE(page.find("Upsampled radar against the lidar"), std::string::npos);
  EXPECT_NE(page.find("_polar.png"), std::string::npos);
  // The raw radar images scored the same way.
  r = testing::RunMillimap("evaluate --polar " + root + "/ds/test/radar --truth " + root +
                           "/ds/test/lidar --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(testing::LastJsonObject(r.output)["frames_scored"].get<int>(), 40);

  // An interrupted run (its header says complete: false) is refused by the commands that read
  // Recordings, unless --allow-incomplete.
  fs::copy(root + "/run", root + "/cut", fs::copy_options::recursive);
  std::string header = ReadText(root + "/cut/recording.yaml");
  header.replace(header.find("complete: true"), 14, "complete: false");
  WriteFileAtomic(root + "/cut/recording.yaml", header);
  for (const std::string& command :
       {"map --run " + root + "/cut --sensor lidar --out " + root + "/cut_map.yaml",
        "radar stats --no-truth --run " + root + "/cut",
        "dataset --format radarhd --runs " + root + "/cut --out " + root + "/cut_ds"}) {
    r = testing::RunMillimap(command);
    EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.output;
    EXPECT_NE(r.output.find("cut/recording.yaml: incomplete (an interrupted run): 40 radar "
                            "frames, 40 lidar scans"),
              std::string::npos)
        << r.output;
    r = testing::RunMillimap(command + " --allow-incomplete");
    EXPECT_EQ(r.exit_code, 0) << command << "\n" << r.output;
    EXPECT_NE(r.output.find("used as it is (--allow-incomplete)"), std::string::npos) << r.output;
  }

  // Bad input: one line naming the file, exit 2, nothing written.
  fs::create_directories(root + "/bad");
  fs::copy_file(root + "/ds/test/radar/R_1_0.png", root + "/bad/R_9_0.png");
  fs::copy_file(root + "/ds/test/radar/R_1_1.png", root + "/bad/R_9_2.png");
  r = testing::RunMillimap("upsample --model " + root + "/model --radar " + root +
                           "/bad --out " + root + "/bad_out");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("R_9_1.png: missing"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(root + "/bad_out"));
  fs::remove(root + "/bad/R_9_2.png");
  WriteImage(root + "/bad/R_9_1.png", cv::Mat(256, 512, CV_8UC1, cv::Scalar(0)));
  r = testing::RunMillimap("upsample --model " + root + "/model --radar " + root +
                           "/bad --out " + root + "/bad_out");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("R_9_1.png: expected a 256 x 64"), std::string::npos) << r.output;
}

// The shipped upsampler (models/pretrained/upsampler) loads and runs; `bench upsample` is where
// its speed is measured, not here.
TEST(RadarhdCli, TheShippedUpsamplerLoadsAndRuns) {
  const testing::CliResult r = testing::RunMillimap("bench upsample --frames 3 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Json bench = testing::LastJsonObject(r.output);
  EXPECT_EQ(bench["history"].get<int>(), 40);
  EXPECT_GT(bench["ms_per_frame_median_1_thread"].get<double>(), 0.0);
}

}  // namespace
}  // namespace millimap
