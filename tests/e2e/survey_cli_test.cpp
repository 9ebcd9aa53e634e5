// `millimap simulate --mode survey` end to end, and what the radar tools say about its output.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "models/features/soi_dataset.h"
#include "sim/recording/recording_reader.h"
#include "sim/recording/survey_stops.h"
#include "tests/e2e/cli_runner.h"
#include "tests/support/test_folder.h"
#include "tools/config/construction_config.h"

namespace millimap {
namespace {

namespace fs = std::filesystem;
using testing::RunMillimap;

TEST(SurveyCli, RecordsLabelledProfilesAndTheRadarToolsRefuseClearly) {
  const fs::path dir = testing::TestFolder();
  // The corridor scene, starting in its west-east corridor (the default start is in the
  // doorless room C), one stop per class, short dwells: 0.2 s = 3 profiles at 10 Hz.
  const std::string trajectory = (dir / "survey.yaml").string();
  std::ofstream(trajectory) << "mode: survey\n"
                               "robot:\n  start: [10.0, 1.0, 0.0]\n"
                               "survey:\n  dwell_s: 0.2\n  targets:\n    max_per_class: 1\n";
  const std::string run = (dir / "run").string();
  auto r = RunMillimap(std::string("-q simulate --scene ") + MILLIMAP_SOURCE_DIR +
                       "/scenes/corridor.yaml --trajectory " + trajectory +
                       " --seed 3 --threads 2 --out " + run);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const RecordingReader reader = RecordingReader::Open(run);
  EXPECT_TRUE(reader.header().complete);
  EXPECT_EQ(reader.header().mode, "survey");
  EXPECT_EQ(reader.num_radar_frames(), 0u);
  EXPECT_EQ(reader.num_lidar_scans(), 0u);
  // Reachable from the corridor: walls, door_a and the lift door at the corridor's north end
  // (the pane's sill is above the radar): one stop per class.
  ASSERT_EQ(reader.num_profiles(), 9u);
  std::set<SemanticClass> labels;
  for (size_t i = 0; i < reader.num_profiles(); ++i) labels.insert(reader.ReadProfile(i).label);
  EXPECT_EQ(labels, (std::set<SemanticClass>{SemanticClass::kWall, SemanticClass::kDoor,
                                             SemanticClass::kLift}));
  // Beside it, the stops and the constructions they faced, which the SOI dataset reads.
  const std::vector<SurveyStopRecord> stops = ReadSurveyStops(run);
  ASSERT_EQ(stops.size(), 3u);
  const ConstructionLibrary library = config::LoadBundledConstructionLibrary();
  for (const SurveyStopRecord& stop : stops) {
    ASSERT_NE(library.Find(stop.construction), nullptr) << stop.construction;
    EXPECT_EQ(library.Find(stop.construction)->semantic_class, stop.label) << stop.construction;
  }
  const SoiDataset sois = LoadSoiDataset({run}, SoiOptions{});
  ASSERT_EQ(sois.samples.size(), 9u);
  for (const SoiSample& sample : sois.samples) {
    EXPECT_EQ(library.Find(sample.kind)->semantic_class, sample.label) << sample.kind;
  }

  r = RunMillimap("-q radar stats --no-truth --run " + run);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("survey"), std::string::npos) << r.output;
  r = RunMillimap("-q map --sensor radar --run " + run + " --out " + (dir / "map.yaml").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no radar frames"), std::string::npos) << r.output;
  r = RunMillimap("-q simulate --mode survey --smoke visibility=3 --seed 1 --scene " +
                  std::string(MILLIMAP_SOURCE_DIR) + "/scenes/corridor.yaml --out " + run + "2");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--smoke"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace millimap
