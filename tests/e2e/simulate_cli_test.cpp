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
  const fs::path dir = fs::temp_directory_path() / ("millimap_sim_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir.string();
}

std::string Simulate(const std::string& out, const std::string& extra) {
  return std::string("-q simulate --scene ") + MILLIMAP_SOURCE_DIR + "/scenes/corridor.yaml --seed 4 " +
         "--duration 1 --smoke visibility=3 --out " + out + " " + extra;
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

}  // namespace
}  // namespace millimap
