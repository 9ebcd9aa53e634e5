#include "tools/pipeline/dataset_benchmark.h"

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <vector>

#include "sim/core/error.h"
#include "sim/core/log.h"
#include "sim/core/progress.h"
#include "sim/scene/embree/embree_scene.h"
#include "sim/scene/generator/building_files.h"
#include "sim/scene/io/scene_loader.h"
#include "sim/simulation/simulation.h"
#include "tools/config/construction_config.h"
#include "tools/config/simulation_config.h"
#include "tools/pipeline/training_set_job.h"

namespace millimap::pipeline {
namespace {

namespace fs = std::filesystem;

GeneratorOptions GeneratorFor(const DatasetBenchmarkOptions& o) {
  GeneratorOptions g;
  g.style = o.style;
  g.floors = o.floors;
  g.seed = o.seed;
  std::string error;
  RequireInput(g.IsValid(&error), "flag '--floors'", error);
  return g;
}

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// One run per floor, each with its own seed (the bench seed plus the floor's index).
std::vector<std::string> SimulateFloors(const DatasetBenchmarkOptions& flags,
                                        const std::vector<std::string>& floors,
                                        const std::string& dir, DatasetBenchmark* report) {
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

DatasetBenchmark RunBench(const DatasetBenchmarkOptions& flags, const std::string& work) {
  DatasetBenchmark report;
  auto start = std::chrono::steady_clock::now();
  const std::vector<std::string> floors =
      SaveGeneratedBuilding(GeneratorFor(flags), work + "/building");
  report.generate_s = SecondsSince(start);

  start = std::chrono::steady_clock::now();
  const std::vector<std::string> run_dirs = SimulateFloors(flags, floors, work + "/runs", &report);
  report.simulate_s = SecondsSince(start);

  TrainingSetOptions set_options;
  set_options.runs = run_dirs;
  set_options.out = work + "/dataset";
  set_options.label = "bench dataset";
  set_options.mapping.poses = mapping::ParsePoseSource(flags.poses, "--poses");
  set_options.mapping.threads = flags.threads;
  set_options.dataset.threads = flags.threads;
  set_options.dataset.patches.seed = flags.seed;
  set_options.target_pairs = flags.pairs;
  fs::remove_all(set_options.out);
  const TrainingSet set = WriteTrainingSet(set_options);
  report.map_s = set.map_s;
  report.write_s = set.write_s;
  report.augmentations = set.augmentations;
  report.pairs = set.result.pairs_written;
  return report;
}

}  // namespace

DatasetBenchmark RunDatasetBenchmark(const DatasetBenchmarkOptions& flags) {
  const bool temporary = flags.work.empty();
  const std::string work =
      temporary
          ? (fs::temp_directory_path() / ("millimap_bench_dataset_" + std::to_string(::getpid())))
                .string()
          : flags.work;
  DatasetBenchmark report;
  try {
    report = RunBench(flags, work);
  } catch (...) {
    if (temporary) fs::remove_all(work);
    throw;
  }
  if (temporary) fs::remove_all(work);
  return report;
}

}  // namespace millimap::pipeline
