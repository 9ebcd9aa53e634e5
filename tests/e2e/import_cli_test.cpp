// End-to-end: `millimap import` on ROS 1 bags written by python3-rosbag (make_ros1_bags.py),
// and the commands downstream of a Recording on the import of a TI radar bag whose header
// stamps are zero and which has no odometry: `radar stats`, and `map --sensor radar --poses
// odom` on the poses from radar ego-motion.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "sim/core/image_io.h"
#include "sim/core/ros_map_io.h"
#include "sim/recording/recording_reader.h"
#include "tests/e2e/cli_runner.h"
#include "tests/support/test_folder.h"

namespace millimap {
namespace {

namespace fs = std::filesystem;
using testing::RunMillimap;

class ImportCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = (testing::ProcessTestRoot() / "ImportCli").string();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const std::string command = std::string(MILLIMAP_PYTHON3) + " " + MILLIMAP_SOURCE_DIR +
                                "/tests/sim/recording/import/make_ros1_bags.py " + dir_;
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
  }
  static std::string dir_;
};
std::string ImportCli::dir_;

TEST_F(ImportCli, ZeroStampBagWithoutOdometryMapsOnEgoMotionPoses) {
  const std::string run = dir_ + "/zero";
  auto r = RunMillimap("import bag " + dir_ + "/zero_stamps.bag --out " + run);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("/ti_mmwave/radar_scan_pcl  sensor_msgs/PointCloud2  (40 messages)"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("record time"), std::string::npos) << r.output;
  const RecordingReader reader = RecordingReader::Open(run);
  ASSERT_EQ(reader.odom_poses().size(), 40u);
  // The rig moved 0.5 m/s along x for 3.9 s; the walls' Doppler says so.
  EXPECT_NEAR(reader.odom_poses().back().x, 1.95, 0.05);
  EXPECT_NEAR(reader.odom_poses().back().y, 0.0, 0.05);

  r = RunMillimap("radar stats --run " + run + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Json stats = testing::LastJsonObject(r.output);
  ASSERT_FALSE(stats.is_null()) << r.output;
  EXPECT_EQ(stats["radar_frames"], 40);

  const std::string map = dir_ + "/zero_map.yaml";
  r = RunMillimap("map --run " + run + " --sensor radar --poses odom --out " + map);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const RosMap grid = LoadRosMap(map);
  // Occupied cells lie on the corridor's walls (y = +-3 m, x = 12 m): the ego-motion poses put
  // every frame's points back where they were.
  int occupied = 0, on_walls = 0;
  for (int row = 0; row < grid.height(); ++row) {
    for (int col = 0; col < grid.width(); ++col) {
      if (grid.Cell(col, row) != CellState::kOccupied) continue;
      const Eigen::Vector2d p = grid.PixelCenter(col, row);
      ++occupied;
      if (std::abs(std::abs(p.y()) - 3.0) < 0.15 || std::abs(p.x() - 12.0) < 0.15) ++on_walls;
    }
  }
  EXPECT_GT(occupied, 30);
  EXPECT_EQ(on_walls, occupied);
}

TEST_F(ImportCli, BadBagsExitWithTwoAndOneClearLine) {
  auto r = RunMillimap("import bag " + dir_ + "/truncated.bag --out " + dir_ + "/t");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(dir_ + "/truncated.bag: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("rosbag reindex"), std::string::npos) << r.output;
  r = RunMillimap("import bag " + dir_ + "/sensors_lz4.bag --radar-topic /radar --out " + dir_ +
                  "/u");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no topic '/radar' (topics: /chatter [std_msgs/String]"),
            std::string::npos)
      << r.output;
  r = RunMillimap("import bag " + dir_ + "/unknown_compression.bag --out " + dir_ + "/v");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("xz2"), std::string::npos) << r.output;
  r = RunMillimap("import bag " + dir_ + "/unknown_compression.bag --salvage --out " + dir_ + "/w");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("salvage: dropped"), std::string::npos) << r.output;
  r = RunMillimap("import ti-uart " + dir_ + "/none.dat --out " + dir_ + "/x");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--cfg"), std::string::npos) << r.output;
}

TEST_F(ImportCli, HelpListsTheImportersAndTheVersionLoadsNoRos) {
  auto r = RunMillimap("import --help");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  for (const char* name : {"bag", "mcap", "db3", "ti-uart"}) {
    EXPECT_NE(r.output.find(name), std::string::npos) << name << "\n" << r.output;
  }
  r = RunMillimap("import bag --help");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("--radar-topic"), std::string::npos) << r.output;
  // `millimap` itself links no ROS library: only millimap-import does.
  r = testing::RunShell(std::string("ldd ") + MILLIMAP_BINARY);
  EXPECT_EQ(r.output.find("rosbag"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace millimap
