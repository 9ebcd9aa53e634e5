// The smoke stress test (tools/pipeline/smoke_stress.h) on the corridor: the reconstruction it is
// given is what its radar rows score, the gates judge the maps asked, and its files are written.

#include "tools/pipeline/smoke_stress.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>

#include "sim/core/json.h"
#include "sim/core/ros_map_io.h"
#include "tests/support/input_error.h"
#include "tests/support/test_folder.h"

namespace millimap::pipeline {
namespace {

namespace fs = std::filesystem;
constexpr double kInf = std::numeric_limits<double>::infinity();
const std::string kCorridor = std::string(MILLIMAP_SOURCE_DIR) + "/scenes/corridor.yaml";

StressOptions CorridorStress(const std::string& out) {
  StressOptions o;
  o.scenario.scene_path = kCorridor;
  o.scenario.duration_s = 1.5;
  o.scenario.seed = 3;
  o.scenario.threads = 2;
  o.visibilities_m = {kInf};
  o.out = out;
  return o;
}

TEST(StressCsv, HasOneLinePerRowWithTheVisibilityAndTheFigures) {
  StressRow row;
  row.visibility_m = 2;
  row.sensor = "lidar";
  row.evaluation.coverage = 0.5;
  row.evaluation.surfaces.fscores = {{0.1, 0.8, 0.4, 0.25}, {0.2, 0, 0, 0.75}};
  row.evaluation.region.iou_occupied = 0.125;
  row.evaluation.surfaces.chamfer_m = 0.3;
  StressRow clear = row;
  clear.visibility_m = kInf;
  clear.sensor = "radar";
  const std::string csv = StressCsv({row, clear});
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "visibility_m,sensor,coverage,precision_0.1,recall_0.1,fscore_0.1,fscore_0.2,"
            "iou_occupied,miou,chamfer_m,mod_hausdorff_m");
  EXPECT_NE(csv.find("\n2,lidar,0.5,0.8,0.4,0.25,0.75,0.125,0,0.3,0\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\ninf,radar,"), std::string::npos) << csv;
}

// A reconstructor that returns the truth itself: the reconstruction rows score the truth (F = 1
// over the radar's region), it is called once per visibility with that visibility's run, and a
// gate the lidar misses in 0.5 m smoke fails the test only when the lidar is gated.
TEST(RunStressTest, ScoresTheGivenReconstructionAndGatesTheAskedMaps) {
  const std::string dir = testing::TestFolder();
  StressOptions o = CorridorStress(dir + "/radar_gated");
  o.visibilities_m = {kInf, 0.5};
  o.model = "stand-in";
  std::vector<std::string> calls;
  o.reconstruct = [&calls](const std::string& model, const std::string& run_dir,
                           mapping::PoseSource poses, const std::string& out_yaml) {
    EXPECT_EQ(model, "stand-in");
    EXPECT_EQ(poses, mapping::PoseSource::kTruth);
    calls.push_back(run_dir + " -> " + out_yaml);
    return ScenarioTruth(kCorridor).occupancy;
  };
  o.gates.min_fscore = 0.99;
  const StressResult radar_gated = RunStressTest(o);
  ASSERT_EQ(calls, (std::vector<std::string>{
                       o.out + "/v_inf/run -> " + o.out + "/v_inf/reconstruction.yaml",
                       o.out + "/v_0.5/run -> " + o.out + "/v_0.5/reconstruction.yaml"}));
  ASSERT_EQ(radar_gated.rows.size(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    const StressRow& row = radar_gated.rows[i];
    EXPECT_EQ(row.sensor, i % 2 == 0 ? "lidar" : "reconstruction");
    EXPECT_EQ(row.visibility_m, i < 2 ? kInf : 0.5);
    EXPECT_EQ(row.gated, i % 2 == 1);
    if (i % 2 == 1) {
      EXPECT_DOUBLE_EQ(row.evaluation.FScoreAt(0.1), 1.0);
    }
  }
  EXPECT_LT(radar_gated.rows[2].evaluation.FScoreAt(0.1), 0.99) << "the lidar in 0.5 m smoke";
  EXPECT_TRUE(radar_gated.Passed()) << radar_gated.failures;
  for (const char* file : {"stress.csv", "stress.json", "stress.png", "v_inf/lidar.yaml",
                           "v_inf/radar.yaml", "v_0.5/run/recording.yaml"}) {
    EXPECT_TRUE(fs::is_regular_file(o.out + "/" + file)) << file;
  }
  const Json json = Json::parse(std::ifstream(o.out + "/stress.json"));
  EXPECT_EQ(json.at("radar_map"), "reconstruction");
  EXPECT_EQ(json.at("pass"), true);

  o.out = dir + "/lidar_gated";
  o.visibilities_m = {0.5};
  o.gated = GatedMaps::kLidar;
  const StressResult lidar_gated = RunStressTest(o);
  EXPECT_FALSE(lidar_gated.Passed());
  EXPECT_EQ(lidar_gated.failures.find(" [lidar at 0.5 m] fscore@0.1m"), 0u)
      << lidar_gated.failures;
  EXPECT_EQ(lidar_gated.failures.find("reconstruction"), std::string::npos);
  // Same scenario, same seed: the same lidar figures.
  EXPECT_EQ(lidar_gated.rows[0].evaluation.FScoreAt(0.1),
            radar_gated.rows[2].evaluation.FScoreAt(0.1));
}

TEST(RunStressTest, RejectsAModelWithoutAReconstructorAndAnEmptyList) {
  StressOptions o = CorridorStress(testing::TestFolder());
  o.model = "models/pretrained/reconstruction";
  EXPECT_NE(testing::InputErrorOf([&] { RunStressTest(o); }).find("reconstructor"),
            std::string::npos);
  o.model.clear();
  o.visibilities_m.clear();
  EXPECT_NE(testing::InputErrorOf([&] { RunStressTest(o); }).find("no visibility"),
            std::string::npos);
}

}  // namespace
}  // namespace millimap::pipeline
