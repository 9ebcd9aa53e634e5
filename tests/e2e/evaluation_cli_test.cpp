// End to end: `evaluate --run` (observed region, F-score, resampling, bad runs), `localize`,
// `stress` and `suite export` / `suite score` on the small corridor scene, robot and hand-held.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "sim/recording/recording_reader.h"
#include "tests/e2e/cli_runner.h"
#include "tests/support/test_folder.h"

namespace millimap {
namespace {

namespace fs = std::filesystem;
using testing::LastJsonObject;
using testing::RunMillimap;
using testing::TestFolder;

const std::string kCorridor = std::string(MILLIMAP_SOURCE_DIR) + "/scenes/corridor.yaml";

std::string SimulateCorridor(const std::string& out, const std::string& extra) {
  const auto r = RunMillimap("-q simulate --scene " + kCorridor + " --seed 3 --duration 4 --out " +
                             out + " " + extra);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return out;
}

double FScore(const Json& json, double tau) {
  for (const Json& f : json.at("fscore")) {
    if (std::abs(f.at("tau_m").get<double>() - tau) < 1e-9) return f.at("fscore").get<double>();
  }
  return -1;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(EvaluateRunCli, ScoresTheObservedRegionOfBothSensors) {
  const std::string run = SimulateCorridor(TestFolder("run"), "");
  auto r = RunMillimap("-q evaluate --run " + run + " --sensor lidar --poses truth --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  Json json = LastJsonObject(r.output);
  const double coverage = json.value("coverage", -1.0);
  EXPECT_GT(coverage, 0.0) << r.output;
  EXPECT_LE(coverage, 1.0) << r.output;
  EXPECT_GT(FScore(json, 0.1), 0.5) << r.output;
  EXPECT_LE(FScore(json, 0.1), FScore(json, 0.2)) << r.output;
  EXPECT_FALSE(json.value("resampled", true));
  EXPECT_TRUE(json.contains("provenance")) << r.output;
  EXPECT_TRUE(json["provenance"].contains("config_hash")) << r.output;

  r = RunMillimap("-q evaluate --run " + run + " --sensor radar --json --min-fscore 0");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  json = LastJsonObject(r.output);
  EXPECT_GT(json.value("surface_cells_seen", 0), 0) << r.output;
  // The radar sees less far than the lidar: 6 m over +-60 degrees against 30 m all round.
  EXPECT_LT(json.value("coverage", 1.0), coverage) << r.output;
}

TEST(EvaluateRunCli, GatesAndResamplingAreReported) {
  const std::string dir = TestFolder();
  const std::string run = SimulateCorridor(dir + "/run", "");
  auto r = RunMillimap("-q map --run " + run + " --sensor lidar --poses truth --resolution 0.05 "
                       "--out " + dir + "/fine.yaml");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = RunMillimap("evaluate --run " + run + " --map " + dir + "/fine.yaml");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("resampled onto the truth's 0.1 m grid"), std::string::npos)
      << r.output;
  // The lidar map is within 0.1 m of every surface it saw, but its 3 cm range noise puts some
  // of its cells one cell off: at a tolerance below the cell size, the gate fails.
  r = RunMillimap("-q evaluate --run " + run + " --map " + dir + "/fine.yaml --json "
                  "--tau 0.05 --min-fscore 0.999");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(LastJsonObject(r.output).value("resampled", false)) << r.output;
  EXPECT_NE(r.output.find("--min-fscore"), std::string::npos) << r.output;
}

TEST(EvaluateRunCli, RunWithoutTheSensorOrThePosesIsBadInput) {
  const std::string dir = TestFolder();
  const std::string run = SimulateCorridor(dir + "/run", "--no-lidar");
  auto r = RunMillimap("evaluate --run " + run + " --sensor lidar");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(r.output.find("millimap: error: "), 0u) << r.output;
  EXPECT_NE(r.output.find("no lidar frames"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  // The same run with its true poses taken away, as an import without ground truth has it.
  std::string header = ReadFile(run + "/recording.yaml");
  const std::string count = "count: ";
  const size_t at = header.find(count, header.find("truth: {file: poses_truth.txt"));
  ASSERT_NE(at, std::string::npos) << header;
  header.replace(at, header.find(',', at) - at, count + "0");
  std::ofstream(run + "/recording.yaml") << header;
  std::ofstream(run + "/poses_truth.txt", std::ios::trunc).close();
  r = RunMillimap("evaluate --run " + run + " --sensor radar");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("ground-truth poses"), std::string::npos) << r.output;
}

TEST(EvaluateRunCli, HandheldRunsFeedTheSamePipeline) {
  const std::string dir = TestFolder();
  const std::string run = SimulateCorridor(dir + "/run", "--mode handheld");
  EXPECT_EQ(RecordingReader::Open(run).header().mode, "handheld");
  auto r = RunMillimap("-q evaluate --run " + run + " --sensor radar --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_GT(LastJsonObject(r.output).value("surface_cells_seen", 0), 0) << r.output;
  // A map made elsewhere from the run (here: its radar grid with the PDR poses) scores too.
  r = RunMillimap("-q map --run " + run + " --sensor radar --out " + dir + "/radar.yaml");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = RunMillimap("-q evaluate --run " + run + " --sensor radar --map " + dir +
                  "/radar.yaml --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_GE(FScore(LastJsonObject(r.output), 0.2), 0.0) << r.output;
}

TEST(LocalizeCli, WritesTrialsAndCdf) {
  const std::string dir = TestFolder();
  const std::string run = SimulateCorridor(dir + "/run", "--no-lidar");
  auto r = RunMillimap("-q scene raster --scene " + kCorridor + " --resolution 0.1 --out " + dir +
                       "/truth.yaml");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = RunMillimap("-q localize --map " + dir + "/truth.yaml --run " + run +
                  " --trials 3 --frames 60 --seed 2 --out " + dir + "/loc --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Json json = LastJsonObject(r.output);
  EXPECT_EQ(json.value("trials", 0), 3) << r.output;
  EXPECT_GE(json.value("translation_mean_m", -1.0), 0.0) << r.output;
  EXPECT_EQ(json.at("odom_alpha").dump(), "[0.02,0.02,0.02,0.02]") << r.output;
  for (const char* file : {"localization.csv", "localization.json", "localization_cdf.png"}) {
    EXPECT_TRUE(fs::is_regular_file(dir + "/loc/" + file)) << file;
  }
  // Same seed, same trials.
  const std::string first = ReadFile(dir + "/loc/localization.csv");
  r = RunMillimap("-q localize --map " + dir + "/truth.yaml --run " + run +
                  " --trials 3 --frames 60 --seed 2 --threads 1 --out " + dir + "/loc");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(ReadFile(dir + "/loc/localization.csv"), first);
  // amcl's own odometry alphas on request.
  r = RunMillimap("-q localize --map " + dir + "/truth.yaml --run " + run +
                  " --trials 3 --frames 60 --seed 2 --odom-alpha 0.2 --out " + dir + "/loc --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(LastJsonObject(r.output).at("odom_alpha").dump(), "[0.2,0.2,0.2,0.2]") << r.output;
}

TEST(StressCli, BadVisibilityIsOneLineExitTwo) {
  const std::string dir = TestFolder();
  for (const std::string list : {"inf,-1", "inf,abc", "5,,2", "0"}) {
    const auto r = RunMillimap("stress --scene " + kCorridor + " --visibility " + list +
                               " --out " + dir);
    EXPECT_EQ(r.exit_code, 2) << list << ": " << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_NE(r.output.find("--visibility"), std::string::npos) << r.output;
  }
}

// The stress curves on the corridor: the lidar's F-score falls in thick smoke, the radar's stays.
TEST(StressCli, CurvesHaveTheExpectedShapes) {
  const std::string dir = TestFolder();
  const auto r = RunMillimap("-q stress --scene " + kCorridor +
                             " --visibility inf,2,0.5 --duration 4 --seed 3 --out " + dir +
                             " --min-fscore 0.01");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* file : {"stress.csv", "stress.json", "stress.png"}) {
    EXPECT_TRUE(fs::is_regular_file(dir + "/" + file)) << file;
  }
  std::ifstream json_file(dir + "/stress.json");
  const Json json = Json::parse(json_file);
  std::map<std::string, std::vector<double>> fscore;
  for (const Json& row : json.at("results")) {
    fscore[row.at("sensor").get<std::string>()].push_back(FScore(row, 0.1));
  }
  ASSERT_EQ(fscore["lidar"].size(), 3u);
  ASSERT_EQ(fscore["radar"].size(), 3u);
  EXPECT_GT(fscore["lidar"][0], 0.5);
  EXPECT_LT(fscore["lidar"][2], 0.5 * fscore["lidar"][0]) << "lidar in 0.5 m visibility";
  EXPECT_NEAR(fscore["radar"][2], fscore["radar"][0], 0.05) << "radar is blind to smoke";
  EXPECT_TRUE(json.at("provenance").contains("git_hash"));
  // A gate the lidar misses in smoke fails the run when it is gated.
  const auto gated = RunMillimap("-q stress --scene " + kCorridor +
                                 " --visibility 0.5 --duration 4 --seed 3 --out " + dir +
                                 "/gated --gate lidar --min-fscore 0.5");
  EXPECT_EQ(gated.exit_code, 1) << gated.output;
}

TEST(SuiteCli, ExportThenScoreOurOwnMapsReproducesTheGoldenFigures) {
  const std::string dir = TestFolder();
  auto r = RunMillimap("-q suite export --out " + dir + "/suite --duration 3 --only office_clear");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(fs::is_regular_file(dir + "/suite/suite.json"));
  std::ifstream manifest_file(dir + "/suite/suite.json");
  const Json manifest = Json::parse(manifest_file);
  EXPECT_EQ(manifest.value("suite_version", 0), 1);
  EXPECT_TRUE(manifest.at("provenance").contains("config_hash"));
  const Json golden = manifest.at("runs").at(0).at("golden").at("radar");
  r = RunMillimap("-q suite score --suite " + dir + "/suite --maps " + dir +
                  "/suite/golden/radar --json --min-fscore 0");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Json scored = LastJsonObject(r.output).at("runs").at(0);
  EXPECT_DOUBLE_EQ(FScore(scored, 0.1), FScore(golden, 0.1)) << r.output;
  EXPECT_DOUBLE_EQ(scored.value("coverage", -1.0), golden.value("coverage", -2.0));
  // A missing map is bad input.
  fs::create_directories(dir + "/empty");
  r = RunMillimap("suite score --suite " + dir + "/suite --maps " + dir + "/empty");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("office_clear.yaml"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace millimap
