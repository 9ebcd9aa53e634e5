// `millimap bench dataset [--style office] [--floors 4] [--pairs 12000] [--json] ...`: a
// training set end to end from the scene, timed by phase: generate, simulate, map, write
// (tools/pipeline/dataset_benchmark.h). JSON keys: floors, radar_frames, lidar_scans, pairs,
// augmentations, generate_s, simulate_s, map_s, write_s, total_s (wall seconds) and
// pairs_per_s (pairs / total_s).

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>

#include "sim/core/error.h"
#include "sim/core/json.h"
#include "tools/cli/command_line.h"
#include "tools/cli/number_checks.h"
#include "tools/commands/commands.h"
#include "tools/commands/shared_flags.h"
#include "tools/pipeline/dataset_benchmark.h"

namespace millimap::tools {
namespace {

struct BenchDatasetFlags {
  pipeline::DatasetBenchmarkOptions options;
  std::string style = "office";
  bool json = false;
};

void PrintReport(const BenchDatasetFlags& f, const pipeline::DatasetBenchmark& r) {
  const pipeline::DatasetBenchmarkOptions& flags = f.options;
  const double per_s = r.pairs / r.total_s();
  if (f.json) {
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
              f.style.c_str(), static_cast<unsigned long long>(flags.seed), flags.threads,
              flags.smoke.c_str());
  std::printf("%-10s %9.2f s\n", "generate", r.generate_s);
  std::printf("%-10s %9.2f s  (%zu radar frames, %zu lidar scans)\n", "simulate", r.simulate_s,
              r.radar_frames, r.lidar_scans);
  std::printf("%-10s %9.2f s\n", "map", r.map_s);
  std::printf("%-10s %9.2f s  (%zu pairs, %d augmented copies per tile)\n", "write", r.write_s,
              r.pairs, r.augmentations);
  std::printf("%-10s %9.2f s  (%.1f pairs/s)\n", "total", r.total_s(), per_s);
}

}  // namespace

void AddBenchDatasetCommand(CLI::App& app, CommandContext& /*context*/) {
  CLI::App* bench = CommandGroup(
      app, "bench", "Benchmarks: the speed of the simulators, the mapping and the dataset");
  CLI::App* cmd = bench->add_subcommand(
      "dataset", "Time a training set end to end: building, runs, maps, augmented pairs");
  auto flags = std::make_shared<BenchDatasetFlags>();
  flags->options.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  cmd->add_option("--style", flags->style, "Building style: office or rooms")
      ->capture_default_str();
  cmd->add_option("--floors", flags->options.floors, "Floors (one run each)")
      ->capture_default_str();
  cmd->add_option("--seed", flags->options.seed, "Seed of the building, runs and augmentation")
      ->capture_default_str();
  cmd->add_option("--pairs", flags->options.pairs, "Pairs to write (at least; the paper: 12000)")
      ->check(Above(0))
      ->capture_default_str();
  cmd->add_option("--duration", flags->options.duration_s,
                  "Simulated seconds per floor (0: the whole coverage route)")
      ->check(AtLeast(0))
      ->capture_default_str();
  cmd->add_option("--smoke", flags->options.smoke, "Smoke of the runs (as `simulate --smoke`)")
      ->capture_default_str();
  cmd->add_option("--poses", flags->options.poses, "Poses the maps use: odom or truth")
      ->capture_default_str();
  AddThreadsFlag(cmd, &flags->options.threads, "Threads (frames, then runs, then pairs)");
  cmd->add_option("--work", flags->options.work,
                  "Keep the building, runs and dataset in this folder");
  cmd->add_flag("--json", flags->json, "Print one JSON object");
  cmd->callback([flags] {
    RequireInput(ParseBuildingStyle(flags->style, &flags->options.style), "flag '--style'",
                 "expected office or rooms, got '" + flags->style + "'");
    PrintReport(*flags, pipeline::RunDatasetBenchmark(flags->options));
  });
}

}  // namespace millimap::tools
