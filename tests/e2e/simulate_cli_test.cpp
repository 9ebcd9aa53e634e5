#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "sim/recording/recording_reader.h"
#include "tests/e2e/cli_runner.h"

namespace millimap {
namespace {

namespace fs = std::filesystem;
using testing::RunMillimap;

std::string TempDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("millimap_sim_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir.string();
}

std::string Simulate(const std::string& out, const std::string& extra) {
  return std::string("-q simulate --scene ") + MILLIMAP_SOURCE_DIR +
         "/scenes/corridor.yaml --seed 4 " + "--duration 1 --smoke visibility=3 --out " + out +
         " " + extra;
}

TEST(SimulateCli, SameBytesWithOneAndTwoThreads) {
  const std::string a = TempDir("t1"), b = TempDir("t2");
  auto r = RunMillimap(Simulate(a, "--threads 1"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = RunMillimap(Simulate(b, "--threads 2"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto diff = std::system(("diff -r " + a + " " + b + " > /dev/null").c_str());
  EXPECT_EQ(diff, 0) << "outputs differ: " << a << " " << b;
  const RecordingReader run = RecordingReader::Open(a);
  EXPECT_TRUE(run.header().complete);
  EXPECT_EQ(run.num_radar_frames(), 30u);  // 1 s at 30 Hz, both ends included: 0 .. 0.967 s
  EXPECT_EQ(run.num_lidar_scans(), 10u);
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(SimulateCli, RefusesToOverwriteAndRejectsBadInput) {
  const std::string out = TempDir("bad");
  fs::create_directories(out);
  { std::ofstream(out + "/keep.txt") << "x"; }
  auto r = RunMillimap(Simulate(out, ""));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(fs::exists(out + "/keep.txt"));
  r = RunMillimap(std::string("simulate --scene ") + MILLIMAP_SOURCE_DIR +
                  "/scenes/corridor.yaml --seed 1 --smoke visibility=0 --out " + out + "2");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("visibility"), std::string::npos) << r.output;
  fs::remove_all(out);
}

TEST(SimulateCli, ARobotThatCannotMoveIsAnInputErrorNotAnEmptyRun) {
  // A 1.6 m x 1.6 m closet: the robot fits, but its start sees all of it, so there is nowhere
  // to drive. Exit 2 with one line naming the map, and no Recording.
  const std::string dir = TempDir("closet");
  fs::create_directories(dir);
  {
    std::ofstream plan(dir + "/closet.yaml");
    plan << "name: closet\nlevel: 0\nceiling_height: 2.5\nwalls:\n  - id: shell\n"
            "    polyline: [[0, 0], [1.7, 0], [1.7, 1.7], [0, 1.7]]\n    closed: true\n"
            "    thickness: 0.1\n    height: 2.5\n    construction: stud_wall\n";
  }
  const auto r = RunMillimap("simulate --no-radar --seed 1 --scene " + dir + "/closet.yaml --out " +
                             dir + "/run");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("cannot move"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir + "/run/recording.yaml"));
  fs::remove_all(dir);
}

TEST(SimulateCli, SummarySaysTheLengthDrivenAndWhenTheReachableAreaIsCovered) {
  // corridor.yaml's route is longer than 5 s: cut there, the summary gives the length driven
  // in those 5 s (at most 0.8 m/s), not the route's.
  const std::string out = TempDir("summary");
  auto r = RunMillimap(std::string("simulate --no-radar --scene ") + MILLIMAP_SOURCE_DIR +
                       "/scenes/corridor.yaml --seed 2 --duration 5 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const size_t at = r.output.find(" m driven");
  ASSERT_NE(at, std::string::npos) << r.output;
  const size_t from = r.output.rfind(' ', at - 1) + 1;
  const double driven = std::stod(r.output.substr(from, at - from));
  EXPECT_GT(driven, 0.5) << r.output;
  EXPECT_LE(driven, 0.8 * 5 + 1e-6) << r.output;
  EXPECT_EQ(r.output.find("reachable area"), std::string::npos) << r.output;
  fs::remove_all(out);
}

}  // namespace
}  // namespace millimap
