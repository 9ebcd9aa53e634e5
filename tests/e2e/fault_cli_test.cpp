// The faults a batch job meets, end to end: SIGKILL at seeded random points of `dataset`,
// `train` and `import` (simulate's: simulate_cli_test.cpp), and a full disk under every writing
// command. Each outcome is one of two: resumed, the output is the uninterrupted one; or the
// commands that read it refuse it with one line. A full disk is exit 74.

#include <gtest/gtest.h>
#include <sys/mount.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <random>
#include <regex>
#include <string>

#include "sim/core/atomic_file.h"
#include "sim/core/ros_map_io.h"
#include "sim/recording/recording_reader.h"
#include "tests/e2e/cli_runner.h"
#include "tests/mapping/dataset/synthetic_run.h"
#include "tests/support/test_folder.h"
#include "tools/fixtures/box_room.h"

namespace millimap {
namespace {
namespace fs = std::filesystem;
using testing::RunMillimap;
using testing::RunMillimapKilledAfter;

constexpr int kKillPoints = 3;  // per command

bool SameTree(const std::string& a, const std::string& b) {
  return std::system(("diff -r " + a + " " + b + " > /dev/null").c_str()) == 0;
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Seconds `args` takes, run to its end (exit 0 asserted by the caller's later checks).
double WallSeconds(const std::string& args, int* exit_code) {
  const auto start = std::chrono::steady_clock::now();
  *exit_code = RunMillimap(args).exit_code;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Kill points drawn from a fixed seed over (5 %, 100 %) of an uninterrupted run's wall time.
std::vector<double> KillPoints(double wall_s, uint32_t seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> at(0.05 * wall_s, wall_s);
  std::vector<double> points;
  for (int i = 0; i < kKillPoints; ++i) points.push_back(at(random));
  return points;
}

TEST(FaultCli, SlowDatasetKilledAtRandomPointsResumesIntoTheUninterruptedTree) {
  const std::string root = testing::TestFolder();
  const std::string run = root + "/run";
  mapping::testing::WriteSyntheticRun(run);
  SaveRosMap(root + "/truth.yaml",
             fixtures::BoxRoomRaster(mapping::testing::SyntheticRunOptions().room, 0.1), "png");
  auto dataset = [&](const std::string& out) {
    return "-q dataset --runs " + run + " --truth " + root + "/truth.yaml --augment 400 --out " +
           out;
  };
  int exit_code = 0;
  const double wall_s = WallSeconds(dataset(root + "/whole"), &exit_code);
  ASSERT_EQ(exit_code, 0);
  int kills = 0, refused = 0, identical = 0;
  for (const double at : KillPoints(wall_s, 23)) {
    const std::string out = root + "/killed_" + std::to_string(kills);
    if (!RunMillimapKilledAfter(dataset(out), at)) continue;
    ++kills;
    // A killed job has no manifest, and training refuses it.
    if (!fs::exists(out + "/manifest.csv")) {
      const auto r = RunMillimap("train --data " + out + " --out " + out + "_model");
      refused += r.exit_code == 2 && r.output.find("manifest.csv") != std::string::npos;
      EXPECT_EQ(r.exit_code, 2) << r.output;
    }
    ASSERT_EQ(RunMillimap(dataset(out)).exit_code, 0);  // the same command again resumes
    identical += SameTree(root + "/whole", out);
  }
  std::cout << "dataset: " << kills << " of " << kKillPoints << " kill points inside a " << wall_s
            << " s job, " << refused << " refused by train, " << identical
            << " resumed identically\n";
  EXPECT_GE(kills, 2);
  EXPECT_EQ(identical, kills);
}

// The sidecar without its wall times, which no two runs share.
std::string SidecarWithoutTimes(const std::string& model) {
  return std::regex_replace(ReadText(model + "/model.yaml"), std::regex("elapsed_s: [0-9.e+-]+"),
                            "elapsed_s: -");
}

TEST(FaultCli, SlowTrainKilledAtRandomPointsResumesToTheSameWeights) {
  const std::string root = testing::TestFolder();
  const std::string configs = std::string(MILLIMAP_SOURCE_DIR) + "/configs/";
  ASSERT_EQ(RunMillimap("-q scene generate --style office --floors 1 --seed 3 --out " + root +
                        "/scene").exit_code, 0);
  ASSERT_EQ(RunMillimap("-q simulate --scene " + root + "/scene/floor_0.yaml --radar " +
                        configs + "radar/radarhd.yaml --lidar " + configs +
                        "lidar/radarhd.yaml --duration 2 --seed 1 --out " + root + "/run")
                .exit_code, 0);
  ASSERT_EQ(RunMillimap("-q dataset --format radarhd --runs " + root + "/run --out " + root +
                        "/ds").exit_code, 0);
  // Eight epochs, so that a kill can fall between checkpoints and torch's start-up is well under
  // half the run; a schedule by steps, not minutes.
  WriteFileAtomic(root + "/tiny.yaml",
                  "network: {history: 4, width: 4, levels: 2}\nbatch: 4\nepochs: 8\n"
                  "threads: 1\nvalidation_frames: 8\n");
  auto train = [&](const std::string& out, bool resume) {
    return "-q train --data " + root + "/ds --out " + out +
           (resume ? " --resume" : " --config " + root + "/tiny.yaml");
  };
  int exit_code = 0;
  const double wall_s = WallSeconds(train(root + "/whole", false), &exit_code);
  ASSERT_EQ(exit_code, 0);
  int kills = 0, refused = 0, identical = 0;
  // One point anywhere; two between 52 % and 85 % of the run: past the first of eight epochs'
  // checkpoints (about 40 %, after torch's start-up), so that a resume from a checkpoint is
  // tried, and far enough from the end that a killed run a little faster than the timed one is
  // still killed (a window up to the end missed its kills when the timed run was the slower).
  std::vector<double> points = KillPoints(wall_s, 31);
  for (size_t i = 1; i < points.size(); ++i) points[i] = 0.5 * wall_s + 0.35 * points[i];
  for (const double at : points) {
    const std::string out = root + "/killed_" + std::to_string(kills);
    if (!RunMillimapKilledAfter(train(out, false), at)) continue;
    ++kills;
    const auto r = RunMillimap(train(out, true));
    if (!fs::exists(out + "/model.yaml")) {  // killed before its first epoch's checkpoint
      refused += r.exit_code == 2 && r.output.find("nothing to resume: no model.yaml") !=
                                         std::string::npos;
      EXPECT_EQ(r.exit_code, 2) << r.output;
      continue;
    }
    ASSERT_EQ(r.exit_code, 0) << r.output;
    // The same weights, byte for byte, and the same losses and validation at every epoch.
    identical += ReadText(out + "/upsampler.pt") == ReadText(root + "/whole/upsampler.pt") &&
                 SidecarWithoutTimes(out) == SidecarWithoutTimes(root + "/whole");
  }
  std::cout << "train: " << kills << " of " << kKillPoints << " kill points inside a " << wall_s
            << " s run, " << refused << " refused (before the first checkpoint), " << identical
            << " resumed to the same weights\n";
  EXPECT_GE(kills, 2);
  EXPECT_GE(identical, 1);
  EXPECT_EQ(identical + refused, kills);
}

class FaultCliImport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    bags_ = new std::string(testing::TestFolder("bags"));
    const std::string command = std::string(MILLIMAP_PYTHON3) + " " + MILLIMAP_SOURCE_DIR +
                                "/tests/sim/recording/import/make_ros1_bags.py " + *bags_;
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
  }
  static std::string* bags_;
};
std::string* FaultCliImport::bags_ = nullptr;

TEST_F(FaultCliImport, ABagImportKilledAtRandomPointsIsRefusedOrWhole) {
  const std::string root = testing::TestFolder();
  auto import = [&](const std::string& out) {
    return "-q import bag " + *bags_ + "/long_drive.bag --out " + out;
  };
  int exit_code = 0;
  const double wall_s = WallSeconds(import(root + "/whole"), &exit_code);
  ASSERT_EQ(exit_code, 0);
  int kills = 0, refused = 0, whole = 0;
  // An import is short: more points, over the whole of it (process start-up included).
  std::mt19937 random(37);
  std::uniform_real_distribution<double> when(0.0, wall_s);
  for (int trial = 0; trial < 4 * kKillPoints; ++trial) {
    const std::string out = root + "/killed_" + std::to_string(trial);
    if (!RunMillimapKilledAfter(import(out), when(random))) continue;
    ++kills;
    const auto r = RunMillimap("radar stats --no-truth --run " + out);
    if (r.exit_code == 0) {
      whole += RecordingReader::Open(out).header().complete && SameTree(root + "/whole", out);
    } else {
      EXPECT_EQ(r.exit_code, 2) << r.output;
      refused += r.exit_code == 2 &&
                 (r.output.find(out + "/recording.yaml: incomplete (an interrupted run)") !=
                      std::string::npos ||
                  r.output.find(out + "/recording.yaml: cannot open file") != std::string::npos);
    }
  }
  std::cout << "import: " << kills << " kills inside a " << wall_s << " s import, " << refused
            << " refused by radar stats, " << whole << " whole (killed after its end)\n";
  EXPECT_GE(kills, 2);
  EXPECT_EQ(refused + whole, kills);
}

// A tmpfs of `bytes` at `dir`, unmounted at the end of the scope; empty() when this machine
// does not let the test mount one (it needs root, as CI has).
class SmallDisk {
 public:
  SmallDisk(const std::string& dir, size_t bytes) : dir_(dir) {
    fs::create_directories(dir);
    const std::string size = "size=" + std::to_string(bytes);
    if (::mount("tmpfs", dir.c_str(), "tmpfs", 0, size.c_str()) != 0) {
      error_ = std::string("cannot mount a tmpfs at ") + dir + ": " + std::strerror(errno);
    }
  }
  ~SmallDisk() {
    if (error_.empty()) ::umount(dir_.c_str());
  }
  const std::string& error() const { return error_; }

 private:
  std::string dir_, error_;
};

TEST(FaultCli, AFullDiskIsExit74AndLeavesNothingThatReadsAsWhole) {
  const std::string root = testing::TestFolder();
  const std::string configs = std::string(MILLIMAP_SOURCE_DIR) + "/configs/";
  // The inputs, on the real disk.
  mapping::testing::WriteSyntheticRun(root + "/run");
  SaveRosMap(root + "/truth.yaml",
             fixtures::BoxRoomRaster(mapping::testing::SyntheticRunOptions().room, 0.1), "png");
  ASSERT_EQ(RunMillimap("-q dataset --runs " + root + "/run --truth " + root +
                        "/truth.yaml --out " + root + "/ds").exit_code, 0);
  const std::string bags = root + "/bags";
  fs::create_directories(bags);
  ASSERT_EQ(std::system((std::string(MILLIMAP_PYTHON3) + " " + MILLIMAP_SOURCE_DIR +
                         "/tests/sim/recording/import/make_ros1_bags.py " + bags).c_str()),
            0);
  struct Case {
    std::string name, write, read, refusal;
  };
  const std::string disk = root + "/disk";
  const std::vector<Case> cases = {
      {"simulate",
       "-q simulate --scene " + std::string(MILLIMAP_SOURCE_DIR) +
           "/scenes/corridor.yaml --duration 3 --seed 1 --out " + disk + "/out",
       "map --run " + disk + "/out --sensor lidar --out " + root + "/map.yaml",
       "/out/recording.yaml: "},
      {"dataset",
       "-q dataset --runs " + root + "/run --truth " + root + "/truth.yaml --augment 40 --out " +
           disk + "/out",
       "train --data " + disk + "/out --out " + root + "/model", "manifest.csv"},
      {"train",
       "-q train --data " + root + "/ds --max-steps 2 --out " + disk + "/out",
       "reconstruct --model " + disk + "/out --run " + root + "/run --out " + root + "/r.yaml",
       "/out"},
      {"import", "-q import bag " + bags + "/long_drive.bag --out " + disk + "/out",
       "radar stats --no-truth --run " + disk + "/out", "/out/recording.yaml: "},
  };
  for (const Case& c : cases) {
    // 64 KiB: room for a header and a few files, not for the whole output.
    const SmallDisk small(disk, 64 * 1024);
    if (!small.error().empty()) GTEST_SKIP() << small.error() << " (needs root, as CI has)";
    const testing::CliResult w = RunMillimap(c.write);
    EXPECT_EQ(w.exit_code, 74) << c.name << ": " << w.output;
    EXPECT_NE(w.output.find("No space left on device"), std::string::npos)
        << c.name << ": " << w.output;
    const testing::CliResult r = RunMillimap(c.read);
    EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.output;
    EXPECT_NE(r.output.find(c.refusal), std::string::npos) << c.name << ": " << r.output;
  }
}

}  // namespace
}  // namespace millimap
