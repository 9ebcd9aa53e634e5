// What stress and suite share (tools/pipeline/scenario_runs.h): the visibility list and its
// errors, the smoke spec, and a short scenario simulated and scored on the corridor.

#include "tools/pipeline/scenario_runs.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sim/scene/io/scene_loader.h"
#include "tests/support/input_error.h"
#include "tests/support/test_folder.h"
#include "tools/config/construction_config.h"

namespace millimap::pipeline {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const std::string kCorridor = std::string(MILLIMAP_SOURCE_DIR) + "/scenes/corridor.yaml";

TEST(ParseVisibilityList, ReadsMetresAndClearAir) {
  EXPECT_EQ(ParseVisibilityList("inf,20,0.5", "--visibility"),
            (std::vector<double>{kInf, 20, 0.5}));
  EXPECT_EQ(ParseVisibilityList("clear", "--visibility"), std::vector<double>{kInf});
}

TEST(ParseVisibilityList, RejectsEmptyNonNumericAndNonPositiveItemsNamingTheFlag) {
  for (const std::string list : {"", "5,,2", "abc", "0", "-1", "nan"}) {
    const std::string error =
        testing::InputErrorOf([&] { ParseVisibilityList(list, "--visibility"); });
    EXPECT_NE(error.find("--visibility"), std::string::npos) << "'" << list << "': " << error;
  }
}

TEST(SmokeSpec, IsClearForInfiniteVisibilityElseTheVisibility) {
  EXPECT_EQ(SmokeSpec(kInf), "clear");
  EXPECT_EQ(SmokeSpec(2.5), "visibility=2.5");
  EXPECT_EQ(VisibilityText(kInf), "inf");
  EXPECT_EQ(VisibilityText(0.5), "0.5");
}

// A scenario's settings change with every setting that changes its run.
TEST(ScenarioSettings, ChangeWithTheSeedTheModeAndTheSmoke) {
  Scenario a;
  a.scene_path = kCorridor;
  Scenario seed = a, mode = a, smoke = a;
  seed.seed = 2;
  mode.mode = "handheld";
  smoke.visibility_m = 5;
  EXPECT_NE(ScenarioSettings(a), ScenarioSettings(seed));
  EXPECT_NE(ScenarioSettings(a), ScenarioSettings(mode));
  EXPECT_NE(ScenarioSettings(a), ScenarioSettings(smoke));
  Scenario threads = a;
  threads.threads = 1;
  EXPECT_EQ(ScenarioSettings(a), ScenarioSettings(threads)) << "the run does not depend on it";
}

// Three seconds on the corridor in clear air: the run records the scenario, and the lidar's map
// scores well over the region it observed while the radar's sparse map scores lower.
TEST(SimulateScenario, RecordsTheScenarioAndItsMapsScoreAgainstTheTruth) {
  Scenario s;
  s.scene_path = kCorridor;
  s.duration_s = 3;
  s.seed = 4;
  s.threads = 2;
  const ConstructionLibrary library = config::LoadBundledConstructionLibrary();
  const TriangleMesh mesh = LoadSceneMesh(kCorridor, library);
  const auto scene = EmbreeScene::Create(mesh);
  const std::string dir = testing::TestFolder() + "/run";
  SimulateScenario(s, mesh, *scene, library, dir);
  const RecordingReader run = RecordingReader::Open(dir);
  EXPECT_EQ(run.header().seed, 4u);
  EXPECT_EQ(run.header().mode, "robot");
  const config::ScoringTruth truth = ScenarioTruth(kCorridor);
  const SensorScore lidar =
      MapAndScore(run, mapping::MapSensor::kLidar, mapping::PoseSource::kTruth, truth, 2);
  const SensorScore radar =
      MapAndScore(run, mapping::MapSensor::kRadar, mapping::PoseSource::kTruth, truth, 2);
  EXPECT_GT(lidar.evaluation.FScoreAt(0.1), 0.7);
  EXPECT_GT(lidar.evaluation.coverage, 0);
  EXPECT_LT(radar.evaluation.FScoreAt(0.1), lidar.evaluation.FScoreAt(0.1));
  EXPECT_EQ(lidar.region.states.size(), truth.occupancy.image.size());
}

}  // namespace
}  // namespace millimap::pipeline
