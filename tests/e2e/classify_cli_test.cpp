// `millimap classify train|eval|map` and `bench classify` end to end on a hand-made survey
// Recording, and the bad inputs they refuse with one line and exit 2.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "sim/core/ros_map_io.h"
#include "sim/recording/recording_writer.h"
#include "tests/e2e/cli_runner.h"
#include "tests/support/test_folder.h"

namespace millimap {
namespace {

namespace fs = std::filesystem;
using testing::RunMillimap;

// Stops facing +x at x = 1.4 + 3 s (s = 0..15), every 4th one of each class; each stop 6
// profiles whose SOI shape is the class's and whose face echo peaks at bin 15 (0.6 m at
// 0.04 m a bin; the radar sits 0.1 m ahead of the body, so the face lies 0.7 m ahead of it).
std::string WriteSurvey(const fs::path& dir, const std::string& name, double bin_m,
                        bool with_lift = true) {
  static const float kShapes[4][6] = {{20, 50, 58, 50, 44, 38},
                                      {20, 46, 52, 49, 47, 40},
                                      {20, 55, 64, 44, 30, 25},
                                      {20, 68, 76, 60, 40, 30}};
  const std::string run = (dir / name).string();
  RecordingHeader header;
  header.mode = "survey";
  header.profiles.present = true;
  header.profiles.unit = "dB";
  header.profiles.bin_size_m = bin_m;
  header.profiles.rate_hz = 10;
  header.profiles.extrinsic = SensorExtrinsic::FromNumbers({0.1, 0, 0.35, 0, 0, 0, 1}, "test");
  RecordingWriter writer(run, header);
  for (int s = 0; s < 16; ++s) {
    const int c = s % 4;
    if (c == 3 && !with_lift) continue;
    for (int i = 0; i < 6; ++i) {
      const double t = 5.0 * s + 0.1 * i;
      writer.AddTruthPose({t, 1.4 + 3 * s, 0.5, 0, 0, 0, 0, 1});
      writer.AddOdomPose({t, 1.4 + 3 * s, 0.5, 0, 0, 0, 0, 1});
      RangeProfile p;
      p.time = t;
      p.label = static_cast<SemanticClass>(c);
      p.bins.assign(64, 20.0f);
      for (int k = 0; k < 6; ++k) p.bins[13 + k] = kShapes[c][k] + 0.3f * ((i * 7 + k * 3) % 5);
      writer.WriteProfile(p);
    }
  }
  writer.Finish();
  return run;
}

TEST(ClassifyCli, TrainEvalMapAndBench) {
  const fs::path dir = testing::TestFolder();
  const std::string run = WriteSurvey(dir, "survey", 0.04);
  const std::string model = (dir / "model").string();
  auto r = RunMillimap("-q classify train --classifier knn --quick --folds 2 --runs " + run +
                       " --out " + model + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Json train = testing::LastJsonObject(r.output);
  EXPECT_GT(train["cv_accuracy"].get<double>(), 0.9) << r.output;
  EXPECT_TRUE(fs::exists(dir / "model" / "model.json"));
  EXPECT_TRUE(fs::exists(dir / "model" / "weights.yaml"));

  r = RunMillimap("-q classify eval --model " + model + " --runs " + run + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Json eval = testing::LastJsonObject(r.output);
  EXPECT_EQ(eval["closed_set"]["samples"].get<int>(), 96);
  EXPECT_GT(eval["closed_set"]["accuracy"].get<double>(), 0.95);

  // A 100 x 20 map of 0.1 m cells from the origin; every surface 0.6 m + 0.1 m ahead of its
  // stop's body: x = 2.1 + 3 s, y = 0.5.
  RosMap map;
  map.image = cv::Mat(20, 500, CV_8UC1, cv::Scalar(254));
  map.resolution = 0.1;
  SaveRosMap((dir / "map.yaml").string(), map);
  r = RunMillimap("-q classify map --model " + model + " --run " + run + " --map " +
                  (dir / "map.yaml").string() + " --out " + (dir / "semantic.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "semantic.png"));
  std::ifstream csv(dir / "semantic.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "stop,t_begin_s,t_end_s,profiles,x_m,y_m,class,confidence,recorded_label");
  int rows = 0;
  while (std::getline(csv, line)) {
    std::vector<std::string> f;
    std::stringstream fields(line);
    for (std::string v; std::getline(fields, v, ',');) f.push_back(v);
    ASSERT_EQ(f.size(), 9u) << line;
    const int stop = std::stoi(f[0]);
    EXPECT_NEAR(std::stod(f[4]), 2.1 + 3 * stop, 0.1) << line;  // within one cell
    EXPECT_NEAR(std::stod(f[5]), 0.5, 0.1) << line;
    EXPECT_EQ(f[6], f[8]) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 16);

  r = RunMillimap("-q bench classify --model " + model + " --sois 200 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_GT(testing::LastJsonObject(r.output)["us_per_soi_single"].get<double>(), 0);
}

// The shipped CNN (models/pretrained/surface_cnn, trained on office seed 1) on a survey of an
// office floor it never saw, five stops of each class (30 profiles a stop).
TEST(ClassifyCli, ShippedCnnClassifiesTheSurfacesOfAnUnseenOfficeFloor) {
  const std::string dir = testing::TestFolder();
  ASSERT_EQ(RunMillimap("-q scene generate --style office --floors 1 --seed 77 --out " + dir + "/b")
                .exit_code,
            0);
  // Keys not given keep the bundled defaults (configs/trajectory/survey_sample.yaml does the same).
  std::ofstream(dir + "/five_per_class.yaml") << "survey:\n  targets:\n    max_per_class: 5\n";
  auto r = RunMillimap("-q simulate --mode survey --seed 5 --trajectory " + dir +
                       "/five_per_class.yaml --scene " + dir + "/b/floor_0.yaml --out " + dir +
                       "/survey");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = RunMillimap("-q classify eval --runs " + dir + "/survey --json");  // no --model: shipped
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Json closed = testing::LastJsonObject(r.output)["closed_set"];
  EXPECT_GE(closed.value("samples", 0), 15 * 30) << r.output;  // lifts: 2 a floor
  EXPECT_GE(closed.value("accuracy", 0.0), 0.75) << r.output;
}

TEST(ClassifyCli, BadInputsGetOneLineAndExit2) {
  const fs::path dir = testing::TestFolder();
  const std::string run = WriteSurvey(dir, "survey", 0.04);
  const std::string model = (dir / "model").string();
  ASSERT_EQ(
      RunMillimap("-q classify train --classifier rsa --folds 2 --runs " + run + " --out " + model)
          .exit_code,
      0);
  auto expect_bad = [](const std::string& args, const std::string& words) {
    const auto r = RunMillimap("-q " + args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(words), std::string::npos) << args << "\n" << r.output;
  };
  // An empty class: no lift stops.
  expect_bad("classify train --classifier rsa --folds 2 --runs " +
                 WriteSurvey(dir, "no_lift", 0.04, false) + " --out " + (dir / "m2").string(),
             "class 'lift': no samples");
  // Profiles of another bin size than the model's.
  expect_bad("classify eval --model " + model + " --runs " + WriteSurvey(dir, "bins", 0.05),
             "m a bin");
  // A model of another SOI width.
  expect_bad("classify eval --model " + model + " --soi-width 5 --runs " + run, "width");
  // A run without profiles.
  RecordingHeader header;
  header.mode = "robot";
  RecordingWriter(((dir / "robot").string()), header).Finish();
  expect_bad("classify eval --model " + model + " --runs " + (dir / "robot").string(),
             "no range profiles");
  expect_bad("classify eval --model " + (dir / "nowhere").string() + " --runs " + run,
             "no model sidecar");
}

}  // namespace
}  // namespace millimap
