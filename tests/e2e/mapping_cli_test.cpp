// End to end: `millimap evaluate` exit codes and JSON keys, `millimap bench mapping --json`.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "mapping/occupancy_grid.h"
#include "sim/core/ros_map_io.h"
#include "tests/e2e/cli_runner.h"
#include "tests/support/test_folder.h"
#include "tools/fixtures/box_room.h"

namespace millimap {
namespace {

using testing::RunMillimap;

// The test's folder with the box room's truth, a lidar map of it and a sparse one.
class EvaluateCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::TestFolder();
    const fixtures::BoxRoom room;
    mapping::OccupancyGridOptions options;
    options.max_range = 30;
    mapping::OccupancyGrid dense(options), sparse(options);
    for (const auto& pose : fixtures::BoxRoomLoop(room, 40, 3.0, 0.25)) {
      dense.InsertScan(fixtures::SimulateBoxRoomScan(room, pose, 1800, 30));
    }
    for (const auto& pose : fixtures::BoxRoomLoop(room, 10, 3.0, 0.25)) {
      sparse.InsertScan(fixtures::SimulateBoxRoomScan(room, pose, 60, 30));
    }
    SaveRosMap(Path("truth.yaml"), fixtures::BoxRoomRaster(room, 0.1), "png");
    SaveRosMap(Path("dense.yaml"), dense.ToRosMap());
    SaveRosMap(Path("sparse.yaml"), sparse.ToRosMap());
  }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  std::string Args(const std::string& map) const {
    return "evaluate --map " + Path(map) + " --truth " + Path("truth.yaml");
  }
  std::filesystem::path dir_;
};

TEST_F(EvaluateCli, JsonKeysAndPassingThresholds) {
  const auto r = RunMillimap(Args("dense.yaml") + " --json --min-iou 0.9 --max-chamfer 0.05");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  for (const char* key :
       {"\"iou_occupied\"", "\"miou\"", "\"l1\"", "\"chamfer_m\"", "\"mod_hausdorff_m\""}) {
    EXPECT_NE(r.output.find(key), std::string::npos) << key << " in " << r.output;
  }
}

TEST_F(EvaluateCli, FailedThresholdExitsOne) {
  // 60 rays per scan see about half of the wall cells: occupied IoU near 0.5.
  const auto r = RunMillimap(Args("sparse.yaml") + " --min-iou 0.9");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("--min-iou"), std::string::npos) << r.output;
}

TEST_F(EvaluateCli, BadInputExitsTwo) {
  std::filesystem::remove(Path("dense.pgm"));  // the YAML now names a missing image
  const auto r = RunMillimap(Args("dense.yaml"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(r.output.find("millimap: error: "), 0u) << r.output;
}

TEST(BenchMappingCli, JsonHasRatio) {
  const auto r = RunMillimap("-q bench mapping --json --scans 4 --repeats 1");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const Json json = testing::LastJsonObject(r.output);
  EXPECT_GT(json.value("ratio_vs_octomap", 0.0), 0.0) << r.output;
  EXPECT_NEAR(json.value("agreement_iou_occupied", 0.0), 1.0, 1e-4) << r.output;
}

}  // namespace
}  // namespace millimap
