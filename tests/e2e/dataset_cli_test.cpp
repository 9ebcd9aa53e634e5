// End to end: `millimap map` and `millimap dataset` on a synthetic box-room run
// (tests/mapping/dataset/synthetic_run.h): outputs, sharded + merged = unsharded (diff -r), a
// resumed job = an uninterrupted one, and one-line errors with exit status 2.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "sim/core/ros_map_io.h"
#include "tests/e2e/cli_runner.h"
#include "tests/mapping/dataset/synthetic_run.h"
#include "tests/support/test_folder.h"
#include "tools/fixtures/box_room.h"

namespace millimap {
namespace {
namespace fs = std::filesystem;

class DatasetCli : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = testing::TestFolder();
    run_ = (root_ / "run_a").string();
    mapping::testing::WriteSyntheticRun(run_);
    SaveRosMap((root_ / "truth.yaml").string(),
               fixtures::BoxRoomRaster(mapping::testing::SyntheticRunOptions().room, 0.1), "png");
  }
  std::string Path(const std::string& name) const { return (root_ / name).string(); }
  fs::path root_;
  std::string run_;
};

TEST_F(DatasetCli, MapWritesRosMapAndPng) {
  const testing::CliResult r = testing::RunMillimap(
      "-q map --run " + run_ + " --sensor lidar --poses truth --out " + Path("m/map.yaml"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(Path("m/map.png")));
  const RosMap map = LoadRosMap(Path("m/map.yaml"));
  EXPECT_NEAR(map.resolution, 0.1, 1e-12);
  EXPECT_EQ(map.width(), 100);
}

TEST_F(DatasetCli, ShardedAndMergedEqualsUnsharded) {
  const std::string common = " --runs " + run_ + " --truth " + Path("truth.yaml") + " --augment 2";
  ASSERT_EQ(testing::RunMillimap("-q dataset" + common + " --out " + Path("whole")).exit_code, 0);
  for (const char* k : {"1/2", "2/2"}) {
    const testing::CliResult r =
        testing::RunMillimap("-q dataset" + common + " --out " + Path("parts") + " --shard " + k);
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  ASSERT_EQ(testing::RunMillimap("-q dataset --merge " + Path("parts")).exit_code, 0);
  EXPECT_EQ(std::system(("diff -r " + Path("whole") + " " + Path("parts")).c_str()), 0);
  // Killed after 5 pairs, then resumed.
  ASSERT_EQ(
      testing::RunMillimap("-q dataset" + common + " --out " + Path("resumed") + " --max-pairs 5")
          .exit_code,
      0);
  EXPECT_FALSE(fs::exists(Path("resumed/manifest.csv")));
  ASSERT_EQ(testing::RunMillimap("-q dataset" + common + " --out " + Path("resumed")).exit_code, 0);
  EXPECT_EQ(std::system(("diff -r " + Path("whole") + " " + Path("resumed")).c_str()), 0);
}

TEST_F(DatasetCli, BadInputExitsTwoWithOneLine) {
  for (const char* shard : {"3/2", "0/0", "x"}) {
    const testing::CliResult r = testing::RunMillimap(
        "dataset --runs " + run_ + " --no-truth --out " + Path("bad") + " --shard " + shard);
    EXPECT_EQ(r.exit_code, 2) << shard << ": " << r.output;
    EXPECT_NE(r.output.find("--shard"), std::string::npos) << r.output;
  }
  const testing::CliResult threads = testing::RunMillimap(
      "dataset --runs " + run_ + " --no-truth --out " + Path("bad") + " --threads 0");
  EXPECT_EQ(threads.exit_code, 2) << threads.output;
  EXPECT_NE(threads.output.find("--threads: expected a number above 0, got 0"), std::string::npos)
      << threads.output;
  mapping::testing::SyntheticRunOptions empty;
  empty.lidar = false;
  empty.radar = false;
  mapping::testing::WriteSyntheticRun(Path("empty_run"), empty);
  const testing::CliResult r = testing::RunMillimap("map --run " + Path("empty_run") +
                                                    " --sensor radar --out " + Path("e.yaml"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("empty_run"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("no radar frames"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace millimap
