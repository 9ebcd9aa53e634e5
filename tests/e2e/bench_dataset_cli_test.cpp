// End to end: `millimap bench dataset` on a tiny case (one floor, 2 s of run, 40 pairs; about 8 s,
// most of it planning the coverage route of a whole generated floor and 60 radar frames), so the
// training-set pipeline (generate -> simulate -> map -> write) cannot rot.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/e2e/cli_runner.h"
#include "tests/support/test_folder.h"

namespace millimap {
namespace {

namespace fs = std::filesystem;
using testing::RunMillimap;

TEST(BenchDatasetCli, SlowTinyBuildingWritesTheAskedPairs) {
  const fs::path work = fs::path(testing::TestFolder()) / "work";
  const auto r = RunMillimap("-q bench dataset --json --floors 1 --duration 2 --pairs 40 --work " +
                             work.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Json json = testing::LastJsonObject(r.output);
  const size_t pairs = json.value("pairs", size_t{0});
  EXPECT_GE(pairs, 40u) << r.output;
  for (const char* key : {"total_s", "pairs_per_s", "simulate_s", "map_s", "write_s"}) {
    EXPECT_GT(json.value(key, 0.0), 0.0) << key << " in " << r.output;
  }
  // Both sensors ran: about 2 s at 30 Hz (radar) and 10 Hz (lidar).
  for (const char* key : {"radar_frames", "lidar_scans"}) EXPECT_GE(json.value(key, 0), 15) << key;
  // The pix2pixHD layout: one manifest row per pair (plus the header), A and B images.
  std::ifstream manifest(work / "dataset" / "manifest.csv");
  size_t rows = 0;
  for (std::string line; std::getline(manifest, line);) ++rows;
  EXPECT_EQ(rows, pairs + 1);
  size_t images = 0;
  for (const char* split : {"train_A", "test_A"}) {
    if (!fs::exists(work / "dataset" / split)) continue;
    for (const auto& entry : fs::directory_iterator(work / "dataset" / split)) {
      images += entry.path().extension() == ".png";
    }
  }
  EXPECT_EQ(images, pairs);
}

TEST(BenchDatasetCli, BadFloorsExitTwo) {
  const auto r = RunMillimap("-q bench dataset --floors 0 --pairs 1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--floors"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace millimap
