// WriteDataset on two synthetic box-room runs: the layout, the A encoding, the manifest, shards
// equal to an unsharded job byte for byte, a resumed job equal to an uninterrupted one, thread
// count independence, and bad shard specs.

#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "mapping/dataset/dataset_writer.h"
#include "mapping/dataset/manifest.h"
#include "mapping/dataset/shard_spec.h"
#include "mapping/occupancy_grid.h"
#include "mapping/recording_mapper.h"
#include "sim/core/error.h"
#include "synthetic_run.h"
#include "tools/fixtures/box_room.h"
#include "tests/support/test_folder.h"

namespace millimap::mapping {
namespace {
namespace fs = std::filesystem;

// Under the folder of this process (removed when its tests pass): ctest runs each test as its
// own process, two at a time, and every process writes the shared runs. The base name stays,
// since pair names derive from it.
std::string TempDir(const std::string& name) {
  const fs::path dir = millimap::testing::ProcessTestRoot() / ("millimap_dataset_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir.parent_path());
  return dir.string();
}

// Every file under `dir` (hidden ones too), relative path -> bytes.
std::map<std::string, std::string> Tree(const std::string& dir) {
  std::map<std::string, std::string> tree;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    const std::string rel = fs::relative(entry.path(), dir).string();
    if (entry.is_directory()) {
      tree[rel + "/"] = "";
      continue;
    }
    std::ifstream in(entry.path(), std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    tree[rel] = s.str();
  }
  return tree;
}

// Two runs (different seeds and odometry), mapped with odometry, with the room as truth.
const std::vector<DatasetRun>& Runs() {
  static const std::vector<DatasetRun> runs = [] {
    std::vector<DatasetRun> result;
    for (int r = 0; r < 2; ++r) {
      testing::SyntheticRunOptions o;
      o.seed = 10 + r;
      o.odom_dx = 0.1 * r;
      o.rays = 360;
      const std::string dir = TempDir("run" + std::to_string(r));
      testing::WriteSyntheticRun(dir, o);
      const RecordingReader reader = RecordingReader::Open(dir);
      RecordingMapOptions options;
      options.sensor = MapSensor::kRadar;
      const RecordingMap radar = MapRecording(reader, options);
      options.sensor = MapSensor::kLidar;
      const RecordingMap lidar = MapRecording(reader, options);
      DatasetRun run = MakeDatasetRun(RunNameFromPath(dir), radar, lidar);
      run.scene = reader.header().scene;
      run.seed = reader.header().seed;
      run.smoke_extinction_per_m = reader.header().smoke_extinction_per_m;
      run.floor = r;
      SetTruth(fixtures::BoxRoomRaster(o.room, 0.1), "box room", &run);
      result.push_back(std::move(run));
    }
    return result;
  }();
  return runs;
}

DatasetOptions SmallOptions() {
  DatasetOptions options;
  options.patches.augmentations = 2;
  options.patches.seed = 5;
  options.test_fraction = 0.3;
  return options;
}

TEST(DatasetWriter, WritesTheAlignedLayoutAndManifest) {
  const std::string dir = TempDir("layout");
  const DatasetResult result = WriteDataset(Runs(), dir, SmallOptions());
  ASSERT_TRUE(result.complete) << result.ToString();
  // Each run's grid is about 100 x 100 cells: 3 x 3 tiles of 64 px at stride 32 (the last flush
  // with the edge), 3 windows per tile.
  const size_t expected = 9 * 3 * 2;
  EXPECT_EQ(result.pairs_total, expected);
  EXPECT_EQ(result.pairs_written, expected);
  EXPECT_FALSE(fs::exists(fs::path(dir) / "journal.txt"));
  std::ifstream in(fs::path(dir) / kManifestFile);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "scene,floor,pose_x,pose_y,pose_yaw,smoke,seed,split,file");
  size_t rows = 0, test = 0, hits_on_occupied = 0;
  std::set<uint8_t> hit_pixels;
  for (uint32_t n = 0; n < 1000; ++n) hit_pixels.insert(HitPixel(n));
  while (std::getline(in, line)) {
    ++rows;
    const std::string split = line.find(",test,") != std::string::npos ? "test" : "train";
    test += split == "test";
    const std::string file = line.substr(line.rfind(',') + 1);
    const cv::Mat a =
        cv::imread((fs::path(dir) / (split + "_A") / file).string(), cv::IMREAD_UNCHANGED);
    const cv::Mat b =
        cv::imread((fs::path(dir) / (split + "_B") / file).string(), cv::IMREAD_UNCHANGED);
    const cv::Mat t =
        cv::imread((fs::path(dir) / (split + "_truth") / file).string(), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(a.type(), CV_8UC3) << file;
    ASSERT_EQ(b.type(), CV_8UC1) << file;
    ASSERT_EQ(t.type(), CV_8UC1) << file;
    ASSERT_EQ(a.size(), cv::Size(64, 64));
    // Channel 0 (blue) holds hit counts, only on cells the radar observed; green only 0 or 255
    // (trajectory); red map_saver pixels.
    for (int y = 0; y < 64; ++y) {
      for (int x = 0; x < 64; ++x) {
        const cv::Vec3b p = a.at<cv::Vec3b>(y, x);
        ASSERT_EQ(hit_pixels.count(p[0]), 1u) << int(p[0]);
        ASSERT_TRUE(p[0] == 0 || p[2] != kUnknownPixel);
        ASSERT_TRUE(p[1] == 0 || p[1] == 255);
        ASSERT_TRUE(p[2] == 0 || p[2] == 254 || p[2] == 205);
        hits_on_occupied += p[0] > 0 && p[2] == kOccupiedPixel;
      }
    }
  }
  EXPECT_EQ(rows, expected);
  EXPECT_GT(hits_on_occupied, 0u);
  EXPECT_GT(test, 0u);
  EXPECT_LT(test, rows);
  // The first row: run 0's first tile, unaugmented, scene and header fields.
  std::ifstream again(fs::path(dir) / kManifestFile);
  std::getline(again, line);
  std::getline(again, line);
  EXPECT_EQ(line.substr(0, 11), "box_room,0,");
  EXPECT_NE(line.find(",0.000000,0.25,10,"), std::string::npos) << line;
  EXPECT_NE(line.find("millimap_dataset_test_run0_t00000_a000.png"), std::string::npos) << line;
  // Its images are the top-left 64 x 64 px of the run's layers: R radar, G trajectory, B lidar.
  const std::string split = line.find(",test,") != std::string::npos ? "test" : "train";
  const std::string file = line.substr(line.rfind(',') + 1);
  const cv::Mat a =
      cv::imread((fs::path(dir) / (split + "_A") / file).string(), cv::IMREAD_UNCHANGED);
  const cv::Mat b =
      cv::imread((fs::path(dir) / (split + "_B") / file).string(), cv::IMREAD_UNCHANGED);
  const cv::Mat t =
      cv::imread((fs::path(dir) / (split + "_truth") / file).string(), cv::IMREAD_UNCHANGED);
  const DatasetRun& run = Runs()[0];
  const cv::Rect tile(0, 0, 64, 64);
  cv::Mat channels[3];
  cv::split(a, channels);
  EXPECT_EQ(cv::countNonZero(channels[2] != run.radar.image(tile)), 0);
  EXPECT_EQ(cv::countNonZero(channels[1] != run.trajectory(tile)), 0);
  EXPECT_EQ(cv::countNonZero(b != run.lidar.image(tile)), 0);
  EXPECT_EQ(cv::countNonZero(t != run.truth(tile)), 0);
  EXPECT_GT(cv::countNonZero(channels[1]), 0);  // the loop passes through the first tile
  // The tile's centre: the grid's origin plus 32 px right and (height - 32) px up.
  char centre[64];
  std::snprintf(centre, sizeof(centre), ",%.3f,%.3f,", run.lidar.origin.x() + 3.2,
                run.lidar.origin.y() + (run.lidar.height() - 32) * 0.1);
  EXPECT_NE(line.find(centre), std::string::npos) << line << " vs " << centre;
}

TEST(DatasetWriter, ShardsUnionEqualsUnshardedByteForByte) {
  const std::string whole = TempDir("whole");
  const std::string sharded = TempDir("sharded");
  WriteDataset(Runs(), whole, SmallOptions());
  for (int k = 1; k <= 3; ++k) {
    const DatasetResult r = WriteDataset(Runs(), sharded, SmallOptions(), ShardSpec{k, 3});
    EXPECT_TRUE(r.complete);
    EXPECT_EQ(r.pairs_in_shard, 18u);
  }
  EXPECT_TRUE(fs::exists(fs::path(sharded) / "manifest-2-of-3.csv"));
  EXPECT_FALSE(fs::exists(fs::path(sharded) / kManifestFile));
  EXPECT_EQ(MergeShardManifests(sharded), 54u);
  EXPECT_TRUE(Tree(whole) == Tree(sharded));
}

TEST(DatasetWriter, UnevenShardsMergeToo) {
  // 54 pairs in 4 shards: 14, 14, 13, 13 rows.
  const std::string whole = TempDir("whole4");
  const std::string sharded = TempDir("sharded4");
  WriteDataset(Runs(), whole, SmallOptions());
  for (int k : {3, 1, 4, 2}) WriteDataset(Runs(), sharded, SmallOptions(), ShardSpec{k, 4});
  MergeShardManifests(sharded);
  EXPECT_TRUE(Tree(whole) == Tree(sharded));
}

TEST(DatasetWriter, MergeNamesTheMissingShard) {
  const std::string sharded = TempDir("missing");
  WriteDataset(Runs(), sharded, SmallOptions(), ShardSpec{1, 3});
  WriteDataset(Runs(), sharded, SmallOptions(), ShardSpec{3, 3});
  try {
    MergeShardManifests(sharded);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("shard 2/3"), std::string::npos) << e.what();
  }
}

TEST(DatasetWriter, ResumedJobEqualsUninterrupted) {
  const std::string whole = TempDir("uninterrupted");
  const std::string resumed = TempDir("resumed");
  WriteDataset(Runs(), whole, SmallOptions());
  DatasetOptions partial = SmallOptions();
  partial.stop_after_pairs = 20;
  const DatasetResult first = WriteDataset(Runs(), resumed, partial);
  EXPECT_FALSE(first.complete);
  EXPECT_EQ(first.pairs_written, 20u);
  EXPECT_FALSE(fs::exists(fs::path(resumed) / kManifestFile));
  EXPECT_TRUE(fs::exists(fs::path(resumed) / "journal.txt"));
  // A killed writer's temporary (pid 2^22 + 1 beyond Linux's pid_max default): removed.
  std::ofstream(fs::path(resumed) / "train_A" / ".x.tmp4194305.png") << "partial";
  // A pair without its A image (killed between its files): rewritten.
  const std::string first_pair = "millimap_dataset_test_run0_t00000_a000.png";
  const bool removed = fs::remove(fs::path(resumed) / "train_A" / first_pair) ||
                       fs::remove(fs::path(resumed) / "test_A" / first_pair);
  ASSERT_TRUE(removed);
  const DatasetResult second = WriteDataset(Runs(), resumed, SmallOptions());
  EXPECT_TRUE(second.complete);
  EXPECT_EQ(second.pairs_skipped, 19u);
  EXPECT_EQ(second.pairs_written, 35u);
  EXPECT_TRUE(Tree(whole) == Tree(resumed));
}

TEST(DatasetWriter, ThreadCountDoesNotChangeBytes) {
  const std::string one = TempDir("one_thread");
  const std::string two = TempDir("two_threads");
  DatasetOptions options = SmallOptions();
  options.threads = 1;
  WriteDataset(Runs(), one, options);
  options.threads = 2;
  WriteDataset(Runs(), two, options);
  EXPECT_TRUE(Tree(one) == Tree(two));
}

TEST(DatasetWriter, OtherParametersInTheSameFolderAreAnError) {
  const std::string dir = TempDir("other_parameters");
  WriteDataset(Runs(), dir, SmallOptions());
  DatasetOptions other = SmallOptions();
  other.patches.seed = 6;
  EXPECT_THROW(WriteDataset(Runs(), dir, other), InputError);
}

TEST(DatasetWriter, RunByRunSplitKeepsEachRunOnOneSide) {
  const std::string dir = TempDir("by_run");
  DatasetOptions options = SmallOptions();
  options.split_by = SplitBy::kRun;
  options.test_fraction = 0.5;
  WriteDataset(Runs(), dir, options);
  std::ifstream in(fs::path(dir) / kManifestFile);
  std::string line;
  std::getline(in, line);
  std::map<std::string, std::set<std::string>> splits;  // run -> splits
  while (std::getline(in, line)) {
    const std::string file = line.substr(line.rfind(',') + 1);
    const std::string run = file.substr(0, file.find("_t0"));
    splits[run].insert(line.find(",test,") != std::string::npos ? "test" : "train");
  }
  ASSERT_EQ(splits.size(), 2u);
  for (const auto& [run, s] : splits) EXPECT_EQ(s.size(), 1u) << run;
}

TEST(DatasetWriter, AugmentationsForPairsReachesTheTarget) {
  // 2 runs x 9 tiles = 18 tiles: 54 pairs need 3 windows per tile, 55 need 4.
  EXPECT_EQ(AugmentationsForPairs(Runs(), SmallOptions(), 54), 2);
  EXPECT_EQ(AugmentationsForPairs(Runs(), SmallOptions(), 55), 3);
  EXPECT_EQ(AugmentationsForPairs(Runs(), SmallOptions(), 1), 0);
}

TEST(ShardSpec, ParsesAndRejects) {
  const ShardSpec s = ParseShardSpec("2/3", "--shard");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 3);
  EXPECT_TRUE(s.Contains(1));
  EXPECT_TRUE(s.Contains(4));
  EXPECT_FALSE(s.Contains(2));
  EXPECT_EQ(s.ManifestName(), "manifest-2-of-3.csv");
  for (const char* bad :
       {"3/2", "0/0", "0/3", "x", "1/", "/2", "-1/2", "1/2/3", "1/x", "", " 1/2"}) {
    try {
      ParseShardSpec(bad, "--shard");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--shard"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace millimap::mapping
