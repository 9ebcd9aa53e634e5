#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <string>

#include "sim/recording/recording_reader.h"
#include "tests/e2e/cli_runner.h"
#include "tests/support/test_folder.h"

namespace millimap {
namespace {

namespace fs = std::filesystem;
using testing::RunMillimap;

std::string Simulate(const std::string& out, const std::string& extra) {
  return std::string("-q simulate --scene ") + MILLIMAP_SOURCE_DIR +
         "/scenes/corridor.yaml --seed 4 " + "--duration 1 --smoke visibility=3 --out " + out +
         " " + extra;
}

TEST(SimulateCli, SameBytesWithOneAndTwoThreads) {
  const std::string a = testing::TestFolder("t1"), b = testing::TestFolder("t2");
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
}

TEST(SimulateCli, RefusesToOverwriteAndRejectsBadInput) {
  const std::string out = testing::TestFolder("bad");
  fs::create_directories(out);
  { std::ofstream(out + "/keep.txt") << "x"; }
  auto r = RunMillimap(Simulate(out, ""));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(fs::exists(out + "/keep.txt"));
  r = RunMillimap(std::string("simulate --scene ") + MILLIMAP_SOURCE_DIR +
                  "/scenes/corridor.yaml --seed 1 --smoke visibility=0 --out " + out + "2");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("visibility"), std::string::npos) << r.output;
}

TEST(SimulateCli, ARobotThatCannotMoveIsAnInputErrorNotAnEmptyRun) {
  // A 1.6 m x 1.6 m closet: the robot fits, but its start sees all of it, so there is nowhere
  // to drive. Exit 2 with one line naming the map, and no Recording.
  const std::string dir = testing::TestFolder("closet");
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
}

TEST(SimulateCli, SummarySaysTheLengthDrivenAndWhenTheReachableAreaIsCovered) {
  // corridor.yaml's route is longer than 5 s: cut there, the summary gives the length driven
  // in those 5 s (at most 0.8 m/s), not the route's.
  const std::string out = testing::TestFolder("summary");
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
}

// The number after the first `label` in `text`, up to `unit` (empty: the end), e.g.
// ("setup 0.2 s", "setup ", " s") is 0.2; -1 when either is missing.
double NumberAfter(const std::string& text, const std::string& label, const std::string& unit) {
  const size_t at = text.find(label);
  if (at == std::string::npos) return -1;
  const size_t from = at + label.size();
  const size_t end = unit.empty() ? text.size() : text.find(unit, from);
  return end == std::string::npos ? -1 : std::stod(text.substr(from, end - from));
}

TEST(SimulateCli, VerboseSaysWhereTheTimeWentAndThePartsAddUp) {
  const std::string out = testing::TestFolder("timing");
  const auto r =
      RunMillimap(std::string("--verbose simulate --scene ") + MILLIMAP_SOURCE_DIR +
                  "/scenes/corridor.yaml --seed 4 --duration 1 --threads 2 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const size_t line = r.output.find("time: ");
  ASSERT_NE(line, std::string::npos) << r.output;
  const std::string timing = r.output.substr(line, r.output.find('\n', line) - line);
  const double setup = NumberAfter(timing, "setup ", " s");
  const double frames = NumberAfter(timing, "frames ", " s");
  const double writing = NumberAfter(timing, "writing ", " s");
  EXPECT_GE(setup, 0) << timing;
  EXPECT_GT(frames, 0) << timing;
  EXPECT_GE(writing, 0) << timing;
  // The summary's wall time holds the three phases.
  const size_t in = r.output.rfind(", in ", line);
  ASSERT_NE(in, std::string::npos) << r.output;
  const double wall = NumberAfter(r.output.substr(in), ", in ", " s");
  EXPECT_LE(setup + frames + writing, wall * 1.001 + 1e-3) << r.output;
  // Both sensors' stages ran on the threads.
  EXPECT_GT(NumberAfter(timing, "radar tracing ", ","), 0) << timing;
  EXPECT_GT(NumberAfter(timing, "radar signal ", ","), 0) << timing;
  EXPECT_GT(NumberAfter(timing, "lidar ", ""), 0) << timing;
}

bool SameTree(const std::string& a, const std::string& b) {
  return std::system(("diff -r " + a + " " + b + " > /dev/null").c_str()) == 0;
}

TEST(SimulateCli, ResumeStartsAfreshAndRefusesAnotherRunOrACompleteOne) {
  const std::string out = testing::TestFolder("resume");
  const std::string whole = testing::TestFolder("resume_whole");
  auto r = RunMillimap(Simulate(out, "--resume"));  // nothing there: a fresh run
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_EQ(RunMillimap(Simulate(whole, "")).exit_code, 0);
  EXPECT_TRUE(SameTree(out, whole));
  r = RunMillimap(Simulate(out, "--resume"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("complete: nothing to resume"), std::string::npos) << r.output;
  // An interrupted run (its header says so), resumed with other flags or another config.
  std::ifstream in(out + "/recording.yaml");
  std::string header((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  header.replace(header.find("complete: true"), 14, "complete: false");
  std::ofstream(out + "/recording.yaml") << header;
  for (const std::string& other :
       {std::string("--no-lidar"),
        std::string("--radar ") + MILLIMAP_SOURCE_DIR + "/configs/radar/radarhd.yaml"}) {
    r = RunMillimap(Simulate(out, "--resume " + other));
    EXPECT_EQ(r.exit_code, 2) << other << ": " << r.output;
    EXPECT_NE(r.output.find("simulate.json: the run was begun with other flags"), std::string::npos)
        << r.output;
  }
  r = RunMillimap(Simulate(out, "--resume --force"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  fs::remove(out + "/simulate.json");
  r = RunMillimap(Simulate(out, "--resume"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("not a run simulate began"), std::string::npos) << r.output;
}

// A batch job's fate: SIGKILL at seeded random points, then resumed (itself killed once more,
// then resumed again, on another thread count). Until resumed, the readers refuse the run with
// one line; resumed, it is the uninterrupted run byte for byte.
TEST(SimulateCli, SlowKilledAtRandomPointsAndResumedIsTheUninterruptedRun) {
  auto run = [](const std::string& out, const std::string& extra) {
    return std::string("-q simulate --scene ") + MILLIMAP_SOURCE_DIR +
           "/scenes/corridor.yaml --seed 8 --duration 3 --smoke visibility=5 --out " + out + " " +
           extra;
  };
  const std::string whole = testing::TestFolder("kill_whole");
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(RunMillimap(run(whole, "--threads 2")).exit_code, 0);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::mt19937 random(29);
  // Kill points in the first 60 % of the timed run: timed while ctest runs another test beside
  // it, the run can take twice as long as the killed ones then do (3.7 s against 1.9 s), and a
  // kill past a run's end kills nothing.
  std::uniform_real_distribution<double> when(0.1 * wall_s, 0.6 * wall_s);
  int kills = 0, refused = 0, identical = 0;
  for (int trial = 0; trial < 3; ++trial) {
    const std::string out = testing::TestFolder("killed_" + std::to_string(trial));
    for (int kill = 0; kill < 2; ++kill) {
      const std::string threads = kill == 0 ? "--threads 2 --resume" : "--threads 1 --resume";
      if (!testing::RunMillimapKilledAfter(run(out, threads), when(random))) break;
      ++kills;
      if (!fs::exists(out + "/recording.yaml") || RecordingReader::Open(out).header().complete) {
        continue;  // killed before its header, or after its last one
      }
      const auto r = RunMillimap("map --run " + out + " --sensor radar --out " + out + ".yaml");
      refused += r.exit_code == 2 &&
                 r.output.find(out + "/recording.yaml: incomplete (an interrupted run): ") !=
                     std::string::npos;
      EXPECT_EQ(r.exit_code, 2) << r.output;
    }
    const auto r = RunMillimap(run(out, "--threads 2 --resume"));
    EXPECT_TRUE(r.exit_code == 0 || r.output.find("nothing to resume") != std::string::npos)
        << r.output;
    identical += SameTree(whole, out) ? 1 : 0;
    fs::remove_all(out);
  }
  std::cout << "simulate: " << kills << " kills in 3 runs of " << wall_s << " s, " << refused
            << " refused by map until resumed, " << identical << " of 3 resumed identically\n";
  EXPECT_GE(kills, 3);
  EXPECT_EQ(identical, 3);
}

}  // namespace
}  // namespace millimap
