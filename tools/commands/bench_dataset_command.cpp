// `millimap bench dataset [--json]`: a training set end to end from the scene, timed by phase,
// as the paper's is built (Lu et al. 2020: 12,000 augmented pairs from a few floors):
//   generate  a building (`scene generate`: office style, 4 floors by default);
//   simulate  a robot run on each floor (coverage route, radar and lidar, wheel odometry, in
//             the chosen smoke; `simulate`), frames computed --threads at a time;
//   map       the radar and lidar grid of each run and its true raster (`dataset`'s mapping,
//             mapping/dataset/dataset_runs.h), runs --threads at a time;
//   write     the augmented pairs in the pix2pixHD layout (`dataset --target-pairs`).
// The folder the phases write (building, runs, dataset) is --work, kept; without it a
// temporary folder, removed at the end. JSON keys: floors, radar_frames, lidar_scans, pairs,
// augmentations, generate_s, simulate_s, map_s, write_s, total_s (wall seconds) and
// pairs_per_s (pairs / total_s).

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "mapping/dataset/dataset_runs.h"
#include "mapping/dataset/dataset_writer.h"
#include "sim/core/error.h"
#include "sim/core/json.h"
#include "sim/core/log.h"
#include "sim/core/progress.h"
#include "sim/scene/embree/embree_scene.h"
#include "sim/scene/generator/building_files.h"
#include "sim/scene/io/scene_loader.h"
#include "sim/simulation/simulation.h"
#include "tools/cli/number_checks.h"
#include "tools/commands/commands.h"
#include "tools/commands/scene_inputs.h"
#include "tools/commands/shared_flags.h"
#include "tools/config/construction_config.h"
#include "tools/config/scene_truth.h"
#include "tools/config/simulation_config.h"

namespace millimap::tools {
namespace {
namespace fs = std::filesystem;

struct BenchDatasetFlags {
  std::string style = "office";
  int floors = 4;
  uint64_t seed = 1;
  size_t pairs = 12000;   // target pair count (at least this many are written)
  double duration_s = 0;  // simulated seconds per floor; 0: the whole coverage route
  std::string smoke = "clear";
  std::string poses = "odom";
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string work;  // empty: a temporary folder, removed at the end
  bool json = false;
};

struct BenchDatasetReport {
  size_t radar_frames = 0, lidar_scans = 0, pairs = 0;
  int augmentations = 0;
  double generate_s = 0, simulate_s = 0, map_s = 0, write_s = 0;
  double total_s() const { return generate_s + simulate_s + map_s + write_s; }
};

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// One run per floor, each with its own seed (the bench seed plus the floor's index).
std::vector<std::string> SimulateFloors(const BenchDatasetFlags& flags,
                                        const std::vector<std::string>& floors,
                                        const std::string& dir, BenchDatasetReport* report) {
  config::SimulationConfigFiles files;  // the bundled configs, robot mode, both sensors
  files.mode = "robot";
  files.smoke = flags.smoke;
  SimulationOptions options = config::LoadSimulationOptions(files);
  options.duration_s = flags.duration_s;
  options.threads = flags.threads;
  const ConstructionLibrary library = config::LoadBundledConstructionLibrary();
  std::vector<std::string> runs;
  for (size_t i = 0; i < floors.size(); ++i) {
    options.scene_path = floors[i];
    options.seed = flags.seed + i;
    runs.push_back(dir + "/" + fs::path(floors[i]).stem().string());
    fs::remove_all(runs.back());
    const TriangleMesh mesh = LoadSceneMesh(floors[i], library);
    const auto scene = EmbreeScene::Create(mesh);
    Progress progress("bench dataset: simulate " + runs.back(), 0);
    const SimulationSummary summary =
        RunSimulation(mesh, *scene, library, options, runs.back(), &progress);
    progress.Finish();
    MM_LOG_INFO("{}: {}", runs.back(), summary.ToString());
    report->radar_frames += summary.radar_frames;
    report->lidar_scans += summary.lidar_scans;
  }
  return runs;
}

BenchDatasetReport RunBench(const BenchDatasetFlags& flags, const std::string& work) {
  BenchDatasetReport report;
  auto start = std::chrono::steady_clock::now();
  const std::vector<std::string> floors = SaveGeneratedBuilding(
      GeneratorOptionsFromFlags(flags.style, flags.floors, flags.seed), work + "/building");
  report.generate_s = SecondsSince(start);

  start = std::chrono::steady_clock::now();
  const std::vector<std::string> run_dirs = SimulateFloors(flags, floors, work + "/runs", &report);
  report.simulate_s = SecondsSince(start);

  start = std::chrono::steady_clock::now();
  mapping::DatasetRunOptions run_options;
  run_options.poses = mapping::ParsePoseSource(flags.poses, "--poses");
  run_options.threads = flags.threads;
  const std::vector<mapping::DatasetRun> runs =
      mapping::BuildDatasetRuns(run_dirs, run_options, config::DatasetSceneTruth());
  report.map_s = SecondsSince(start);

  start = std::chrono::steady_clock::now();
  mapping::DatasetOptions options;
  options.threads = flags.threads;
  options.patches.seed = flags.seed;
  options.patches.augmentations = mapping::AugmentationsForPairs(runs, options, flags.pairs);
  report.augmentations = options.patches.augmentations;
  const std::string dataset = work + "/dataset";
  fs::remove_all(dataset);
  Progress progress("bench dataset: pairs", mapping::DatasetPairsInShard(runs, options));
  const mapping::DatasetResult result =
      mapping::WriteDataset(runs, dataset, options, {}, &progress);
  progress.Finish();
  report.pairs = result.pairs_written;
  report.write_s = SecondsSince(start);
  return report;
}

void PrintReport(const BenchDatasetFlags& flags, const BenchDatasetReport& r) {
  const double per_s = r.pairs / r.total_s();
  if (flags.json) {
    const Json json = {{"floors", flags.floors},
                       {"radar_frames", r.radar_frames},
                       {"lidar_scans", r.lidar_scans},
                       {"pairs", r.pairs},
                       {"augmentations", r.augmentations},
                       {"generate_s", r.generate_s},
                       {"simulate_s", r.simulate_s},
                       {"map_s", r.map_s},
                       {"write_s", r.write_s},
                       {"total_s", r.total_s()},
                       {"pairs_per_s", per_s}};
    std::printf("%s\n", JsonLine(json).c_str());
    return;
  }
  std::printf("%d-floor %s building, seed %llu, %d threads, smoke %s\n", flags.floors,
              flags.style.c_str(), static_cast<unsigned long long>(flags.seed), flags.threads,
              flags.smoke.c_str());
  std::printf("%-10s %9.2f s\n", "generate", r.generate_s);
  std::printf("%-10s %9.2f s  (%zu radar frames, %zu lidar scans)\n", "simulate", r.simulate_s,
              r.radar_frames, r.lidar_scans);
  std::printf("%-10s %9.2f s\n", "map", r.map_s);
  std::printf("%-10s %9.2f s  (%zu pairs, %d augmented copies per tile)\n", "write", r.write_s,
              r.pairs, r.augmentations);
  std::printf("%-10s %9.2f s  (%.1f pairs/s)\n", "total", r.total_s(), per_s);
}

void RunBenchDataset(const BenchDatasetFlags& flags) {
  const bool temporary = flags.work.empty();
  const std::string work =
      temporary
          ? (fs::temp_directory_path() / ("millimap_bench_dataset_" + std::to_string(::getpid())))
                .string()
          : flags.work;
  BenchDatasetReport report;
  try {
    report = RunBench(flags, work);
  } catch (...) {
    if (temporary) fs::remove_all(work);
    throw;
  }
  if (temporary) fs::remove_all(work);
  PrintReport(flags, report);
}

}  // namespace

void AddBenchDatasetCommand(CLI::App& app, CommandContext& /*context*/) {
  CLI::App* bench = CommandGroup(
      app, "bench", "Benchmarks: the speed of the simulators, the mapping and the dataset");
  CLI::App* cmd = bench->add_subcommand(
      "dataset", "Time a training set end to end: building, runs, maps, augmented pairs");
  auto flags = std::make_shared<BenchDatasetFlags>();
  cmd->add_option("--style", flags->style, "Building style: office or rooms")
      ->capture_default_str();
  cmd->add_option("--floors", flags->floors, "Floors (one run each)")->capture_default_str();
  cmd->add_option("--seed", flags->seed, "Seed of the building, runs and augmentation")
      ->capture_default_str();
  cmd->add_option("--pairs", flags->pairs, "Pairs to write (at least; the paper: 12000)")
      ->check(Above(0))
      ->capture_default_str();
  cmd->add_option("--duration", flags->duration_s,
                  "Simulated seconds per floor (0: the whole coverage route)")
      ->check(AtLeast(0))
      ->capture_default_str();
  cmd->add_option("--smoke", flags->smoke, "Smoke of the runs (as `simulate --smoke`)")
      ->capture_default_str();
  cmd->add_option("--poses", flags->poses, "Poses the maps use: odom or truth")
      ->capture_default_str();
  AddThreadsFlag(cmd, &flags->threads, "Threads (frames, then runs, then pairs)");
  cmd->add_option("--work", flags->work, "Keep the building, runs and dataset in this folder");
  cmd->add_flag("--json", flags->json, "Print one JSON object");
  cmd->callback([flags] { RunBenchDataset(*flags); });
}

}  // namespace millimap::tools
