// End to end: the `scene` subcommands (generate, import --map, raster, show) write what they
// promise, and bad input exits 2 with one line naming the file or flag.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <string>

#include "sim/core/ros_map_io.h"
#include "sim/scene/io/floor_plan_io.h"
#include "tests/e2e/cli_runner.h"
#include "tests/support/test_folder.h"
#include "tools/config/construction_config.h"

namespace millimap {
namespace {

using testing::CliResult;
using testing::RunMillimap;

std::string ReadBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

// One line "millimap: error: ..." that names `what`, and exit code 2.
void ExpectOneLineError(const CliResult& r, const std::string& what) {
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(r.output.find("millimap: error: "), 0u) << r.output;
  EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << "more than one line: " << r.output;
  EXPECT_NE(r.output.find(what), std::string::npos) << what << " not in " << r.output;
}

class SceneCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::TestFolder(); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  void Write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
  }
  std::filesystem::path dir_;
};

const std::string kCorridor = std::string(MILLIMAP_SOURCE_DIR) + "/scenes/corridor.yaml";

TEST_F(SceneCli, GenerateIsDeterministicAndValid) {
  for (const char* out : {"a", "b"}) {
    const auto r =
        RunMillimap("-q scene generate --style rooms --floors 1 --seed 5 --out " + Path(out));
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  ASSERT_EQ(RunMillimap("-q scene generate --style rooms --floors 1 --seed 6 --out " + Path("c"))
                .exit_code,
            0);
  const std::string a = ReadBytes(dir_ / "a" / "floor_0.yaml");
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, ReadBytes(dir_ / "b" / "floor_0.yaml"));
  EXPECT_NE(a, ReadBytes(dir_ / "c" / "floor_0.yaml"));
  EXPECT_FALSE(std::filesystem::exists(dir_ / "a" / "floor_1.yaml"));
  const FloorPlan plan =
      LoadValidFloorPlan(Path("a/floor_0.yaml"), config::LoadBundledConstructionLibrary());
  EXPECT_FALSE(plan.walls.empty());
}

TEST_F(SceneCli, GenerateWithDrawnConstructionsWritesALibraryTheFloorsName) {
  ASSERT_EQ(RunMillimap("-q scene generate --style office --floors 2 --seed 3 "
                        "--draw-constructions 2 --out " +
                        Path("d"))
                .exit_code,
            0);
  const std::string yaml = ReadBytes(dir_ / "d" / "floor_1.yaml");
  EXPECT_NE(yaml.find("constructions: constructions.yaml\n"), std::string::npos);
  EXPECT_NE(yaml.find("stud_wall_d"), std::string::npos);
  const ConstructionLibrary own = config::LoadConstructionLibrary(Path("d/constructions.yaml"));
  ASSERT_NE(own.Find("hollow_wood_door_d2"), nullptr);
  EXPECT_EQ(own.Find("hollow_wood_door_d3"), nullptr);
  // Every command that loads the floor reads the building's library.
  const auto r =
      RunMillimap("-q scene show --scene " + Path("d/floor_1.yaml") + " --out " + Path("top.png"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  ExpectOneLineError(RunMillimap("-q scene generate --draw-constructions -1 --out " + Path("y")),
                     "--draw-constructions");
}

TEST_F(SceneCli, GenerateRejectsAnUnknownStyle) {
  ExpectOneLineError(RunMillimap("-q scene generate --style castle --out " + Path("x")), "--style");
  EXPECT_FALSE(std::filesystem::exists(dir_ / "x" / "floor_0.yaml"));
}

TEST_F(SceneCli, ImportMapGivesAValidPlan) {
  const std::string map = std::string(MILLIMAP_SOURCE_DIR) + "/scenes/maps/small_house.yaml";
  const auto r = RunMillimap("-q scene import --map " + map + " --out " + Path("house.yaml"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const FloorPlan plan =
      LoadValidFloorPlan(Path("house.yaml"), config::LoadBundledConstructionLibrary());
  EXPECT_GT(plan.walls.size(), 3u);
}

TEST_F(SceneCli, RasterWritesTheMapAndTheLabels) {
  const auto r = RunMillimap("-q scene raster --scene " + kCorridor + " --resolution 0.1 --out " +
                             Path("gt.yaml"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(std::filesystem::exists(dir_ / "gt.pgm"));
  const RosMap map = LoadRosMap(Path("gt.yaml"));
  EXPECT_NEAR(map.resolution, 0.1, 1e-9);
  // The corridor plan spans x 0 .. 24 m, y -5 .. 14 m plus walls and the 0.5 m margin.
  EXPECT_GT(map.width(), 240);
  EXPECT_GT(map.height(), 190);
  const Eigen::Vector2i corridor = map.WorldToPixel({8.0, 1.0});
  EXPECT_EQ(map.Cell(corridor.x(), corridor.y()), CellState::kFree);
  EXPECT_EQ(map.Cell(0, 0), CellState::kUnknown);
  const cv::Mat labels = cv::imread(Path("gt_labels.png"), cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(labels.empty());
  EXPECT_EQ(labels.type(), CV_8UC1);
  EXPECT_EQ(labels.cols, map.width());
  EXPECT_EQ(labels.rows, map.height());
}

TEST_F(SceneCli, ShowWritesAPng) {
  const auto r = RunMillimap("-q scene show --scene " + kCorridor + " --resolution 0.1 --out " +
                             Path("top.png"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(ReadBytes(dir_ / "top.png").substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  const cv::Mat image = cv::imread(Path("top.png"), cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty());
  EXPECT_GT(image.cols, 240);
}

TEST_F(SceneCli, BadScenesExitTwoNamingTheFile) {
  Write("malformed.yaml", "name: broken\nwalls: [[[\n");
  std::string plan = ReadBytes(kCorridor);
  const size_t at = plan.find("construction: stud_wall");
  ASSERT_NE(at, std::string::npos);
  plan.replace(at, std::string("construction: stud_wall").size(), "construction: cardboard_x");
  Write("unknown.yaml", plan);
  for (const std::string name : {"malformed.yaml", "unknown.yaml", "missing.yaml"}) {
    for (const char* command : {"raster", "show"}) {
      SCOPED_TRACE(name + " " + command);
      const std::string out = Path(std::string("out.") + (command[0] == 'r' ? "yaml" : "png"));
      const auto r = RunMillimap(std::string("-q scene ") + command + " --scene " + Path(name) +
                                 " --out " + out);
      ExpectOneLineError(r, Path(name));
      if (name == "unknown.yaml") {
        EXPECT_NE(r.output.find("cardboard_x"), std::string::npos) << r.output;
      }
    }
  }
  ExpectOneLineError(
      RunMillimap("-q scene import --map " + Path("missing.yaml") + " --out " + Path("out.yaml")),
      Path("missing.yaml"));
}

}  // namespace
}  // namespace millimap
