// The frozen suite (tools/pipeline/suite_manifest.h, suite_score.h) on a hand-made suite of one
// square room: the manifest reads back as written, and a user's maps score as their distance to
// the truth says, beside the golden figures, gated.

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <filesystem>
#include <limits>

#include "mapping/visible_truth.h"
#include "sim/core/atomic_file.h"
#include "sim/core/ros_map_io.h"
#include "tests/support/input_error.h"
#include "tests/support/test_folder.h"
#include "tools/pipeline/suite_manifest.h"
#include "tools/pipeline/suite_score.h"

namespace millimap::pipeline {
namespace {

// A 4 m square room's walls (one cell thick, 0.1 m cells) in a 5 m map, shifted `shift` cells.
RosMap Room(int shift = 0) {
  RosMap map;
  map.resolution = 0.1;
  map.image = cv::Mat(50, 50, CV_8UC1, cv::Scalar(kFreePixel));
  cv::rectangle(map.image, cv::Point(5 + shift, 5), cv::Point(44 + shift, 44),
                cv::Scalar(kOccupiedPixel), 1);
  return map;
}

SuiteManifest OneRoomManifest() {
  SuiteManifest m;
  m.scenes = {{"room", "scenes/room.yaml", "truth/room.yaml", "truth/room_glass.png", "by hand"}};
  SuiteRun run;
  run.id = "room_clear";
  run.scene = "room";
  run.mode = "robot";
  run.seed = 5;
  run.duration_s = 3;
  run.visibility_m = std::numeric_limits<double>::infinity();
  run.run = "runs/room_clear";
  run.regions["radar"] = {"regions/room_clear_radar.yaml", 0};
  run.golden["radar"] = {{"fscore", Json::array({{{"tau_m", 0.1}, {"fscore", 0.42}}})}};
  m.runs = {run};
  m.provenance = {{"config_hash", "fnv1a64:0123"}};
  return m;
}

// Writes the suite: its truth, the radar's region (the whole room) and suite.json.
std::string WriteSuite(const std::string& dir) {
  SuiteManifest m = OneRoomManifest();
  const RosMap truth = Room();
  const mapping::ObservedRegion region =
      mapping::WholeTruthRegion(truth, cv::Mat(), /*faces_only=*/false, false);
  m.runs[0].regions["radar"].all_surface = region.all_surface;
  for (const char* sub : {"truth", "regions"}) std::filesystem::create_directories(dir + "/" + sub);
  SaveRosMap(dir + "/truth/room.yaml", truth, "png");
  SaveRosMap(dir + "/regions/room_clear_radar.yaml", mapping::RegionMap(truth, region), "png");
  WriteFileAtomic(dir + "/suite.json", ManifestJson(m).dump(2));
  return dir;
}

TEST(SuiteManifest, ReadsBackAsWritten) {
  const std::string dir = testing::TestFolder();
  const SuiteManifest m = OneRoomManifest();
  WriteFileAtomic(dir + "/suite.json", ManifestJson(m).dump(2));
  const SuiteManifest back = ReadSuiteManifest(dir);
  EXPECT_EQ(ManifestJson(back), ManifestJson(m));
  EXPECT_TRUE(std::isinf(back.runs.at(0).visibility_m));
  EXPECT_EQ(back.Scene("room").truth, "truth/room.yaml");
  EXPECT_NE(testing::InputErrorOf([&] { back.Scene("hall"); }).find("'hall'"), std::string::npos);
}

TEST(SuiteManifest, AnotherVersionOrAMissingKeyNamesTheFileAndKey) {
  const std::string dir = testing::TestFolder();
  Json json = ManifestJson(OneRoomManifest());
  json["suite_version"] = 2;
  WriteFileAtomic(dir + "/suite.json", json.dump());
  std::string error = testing::InputErrorOf([&] { ReadSuiteManifest(dir); });
  EXPECT_NE(error.find("suite.json: key 'suite_version'"), std::string::npos) << error;
  json = ManifestJson(OneRoomManifest());
  json.erase("taus_m");
  WriteFileAtomic(dir + "/suite.json", json.dump());
  error = testing::InputErrorOf([&] { ReadSuiteManifest(dir); });
  EXPECT_NE(error.find("key 'taus_m'"), std::string::npos) << error;
}

// The truth itself scores F = 1 and coverage 1; the room shifted by 3 cells (0.3 m, beyond both
// tolerances) keeps only the two walls the shift runs along, and fails a gate the truth passes.
TEST(ScoreSuite, ScoresEachMapAgainstTheTruthBesideTheGoldenFigures) {
  const std::string dir = testing::TestFolder();
  const std::string suite = WriteSuite(dir + "/suite");
  SuiteScoreOptions o;
  o.suite = suite;
  o.maps = dir + "/maps";
  o.gates.min_fscore = 0.9;
  std::filesystem::create_directories(o.maps);
  SaveRosMap(o.maps + "/room_clear.yaml", Room(), "png");
  SuiteScoreResult exact = ScoreSuite(o);
  ASSERT_EQ(exact.runs.size(), 1u);
  EXPECT_DOUBLE_EQ(exact.runs[0].evaluation.FScoreAt(0.1), 1.0);
  EXPECT_DOUBLE_EQ(exact.runs[0].evaluation.coverage, 1.0);
  EXPECT_DOUBLE_EQ(exact.runs[0].golden_radar_fscore, 0.42);
  EXPECT_TRUE(std::isnan(exact.runs[0].golden_lidar_fscore)) << "no lidar golden figure";
  EXPECT_TRUE(exact.Passed());
  const Json json = SuiteScoreJson(o, exact);
  EXPECT_EQ(json.at("pass"), true);
  EXPECT_EQ(json.at("runs").at(0).at("golden").at("radar"),
            OneRoomManifest().runs[0].golden.at("radar"));

  SaveRosMap(o.maps + "/room_clear.yaml", Room(3), "png");
  const SuiteScoreResult shifted = ScoreSuite(o);
  const double f = shifted.runs[0].evaluation.FScoreAt(0.1);
  EXPECT_GT(f, 0.3);
  EXPECT_LT(f, 0.7);
  EXPECT_FALSE(shifted.Passed());
  EXPECT_NE(shifted.failures.find("[room_clear] fscore@0.1m"), std::string::npos)
      << shifted.failures;
}

TEST(ScoreSuite, AMissingMapOrRegionNamesTheFile) {
  const std::string dir = testing::TestFolder();
  SuiteScoreOptions o;
  o.suite = WriteSuite(dir + "/suite");
  o.maps = dir + "/maps";
  std::filesystem::create_directories(o.maps);
  std::string error = testing::InputErrorOf([&] { ScoreSuite(o); });
  EXPECT_NE(error.find("room_clear.yaml"), std::string::npos) << error;
  SaveRosMap(o.maps + "/room_clear.yaml", Room(), "png");
  o.sensor = "lidar";
  error = testing::InputErrorOf([&] { ScoreSuite(o); });
  EXPECT_NE(error.find("no observed region for the lidar"), std::string::npos) << error;
}

}  // namespace
}  // namespace millimap::pipeline
