// `millimap dataset`: a pix2pixHD aligned training set from recorded runs
// (mapping/dataset/dataset_writer.h; layout and formats in mapping/dataset/README.md).
//
//   millimap dataset --runs RUN... --out DS [--shard k/N] [--augment N | --target-pairs P] [--seed S]
//                    [--test-fraction F] [--split-by tile|run] [--poses odom|truth]
//                    [--truth MAP.yaml...] [--no-truth] [--resolution 0.1] [--radius 6]
//                    [--threads 2]
//                    [--max-pairs N]
//   millimap dataset --merge DS       (after the N jobs of a sharded dataset)
//
// Per run: the radar map and the radar's trajectory (input A), the lidar map (target B), both
// with the chosen poses, and the true map: the run's scene (recording.yaml `scene`: a floor plan,
// mesh scene or ROS map as sim/scene/scene_loader.h reads it, looked up as given, then beside
// the run, then in the data folder) rasterised on the run's grid over the lidar's height slice,
// or --truth (one map for all runs, or one per run, in order).

#include <algorithm>
#include <atomic>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <thread>
#include <string>
#include <vector>

#include "mapping/dataset/dataset_writer.h"
#include "mapping/dataset/manifest.h"
#include "mapping/recording_mapper.h"
#include "sim/core/error.h"
#include "sim/core/log.h"
#include "sim/core/progress.h"
#include "sim/core/ros_map_io.h"
#include "sim/recording/recording_reader.h"
#include "sim/core/config_node.h"
#include "sim/scene/ground_truth.h"
#include "sim/scene/scene_loader.h"
#include "tools/commands/commands.h"
#include "tools/config/config_paths.h"
#include "tools/config/construction_config.h"

namespace millimap::tools {
namespace {
namespace fs = std::filesystem;

struct DatasetFlags {
  std::vector<std::string> runs, truth;
  std::string out, shard, merge, poses = "odom", split_by = "tile";
  int augment = 3;
  size_t target_pairs = 0;
  uint64_t seed = 1;
  double test_fraction = 0.1;
  double resolution = 0.1;
  double radius = 6.0;
  int threads = 2;
  size_t max_pairs = 0;
  bool no_truth = false;
};

// The scene file a run's header names: as given, else relative to the run, else to the data
// folder. InputError naming the run when none exists.
std::string FindScene(const std::string& scene, const std::string& run) {
  RequireInput(!scene.empty(), run + "/recording.yaml: key 'scene'",
               "the run names no scene; give its true map with --truth or use --no-truth");
  for (const fs::path& candidate :
       {fs::path(scene), fs::path(run) / scene, fs::path(config::DataDir()) / scene}) {
    if (fs::is_regular_file(candidate)) return candidate.string();
  }
  ThrowInputError(run + "/recording.yaml: key 'scene'",
                  "scene file '" + scene + "' not found (as given, beside the run, or in " +
                      config::DataDir() + "); give the true map with --truth or use --no-truth");
}

mapping::DatasetRun BuildRun(const std::string& dir, const DatasetFlags& flags, size_t index,
                             const ConstructionLibrary* library) {
  const RecordingReader reader = RecordingReader::Open(dir);
  mapping::RecordingMapOptions options;
  options.poses = mapping::ParsePoseSource(flags.poses, "--poses");
  options.resolution = flags.resolution;
  options.radar_sensing_radius = flags.radius;
  options.sensor = mapping::MapSensor::kRadar;
  const mapping::RecordingMap radar = mapping::MapRecording(reader, options);
  options.sensor = mapping::MapSensor::kLidar;
  const mapping::RecordingMap lidar = mapping::MapRecording(reader, options);
  mapping::DatasetRun run = mapping::MakeDatasetRun(mapping::RunNameFromPath(dir), radar, lidar);
  const RecordingHeader& header = reader.header();
  run.scene = header.scene;
  run.seed = header.seed;
  run.smoke_extinction_per_m = header.smoke_extinction_per_m;
  if (flags.no_truth) return run;
  if (!flags.truth.empty()) {
    const std::string& path = flags.truth.size() == 1 ? flags.truth[0] : flags.truth.at(index);
    mapping::SetTruth(LoadRosMap(path), path, &run);
    return run;
  }
  const std::string scene = FindScene(header.scene, dir);
  // A floor plan's `level` is the floor number (scenes/README.md); other scenes are floor 0.
  const ConfigNode root = ConfigNode::LoadFile(scene);
  if (root.Has("level")) run.floor = root["level"].As<int>();
  GroundTruthOptions truth_options;
  truth_options.band_min_z = options.lidar_z_min;  // the slice the lidar map sees
  truth_options.band_max_z = options.lidar_z_max;
  const GroundTruth truth = RasteriseGroundTruth(LoadSceneMesh(scene, *library),
                                                 OptionsOnGridOf(run.lidar, truth_options));
  run.truth = truth.occupancy.image;
  return run;
}

void RunDataset(const DatasetFlags& flags) {
  if (!flags.merge.empty()) {
    RequireInput(flags.runs.empty() && flags.out.empty(), "--merge",
                 "expected --merge DS alone, without --runs or --out");
    const size_t rows = mapping::MergeShardManifests(flags.merge);
    MM_LOG_INFO("{}: merged {} manifest rows into {}", flags.merge, rows, mapping::kManifestFile);
    return;
  }
  RequireInput(!flags.runs.empty(), "--runs", "expected one or more run directories");
  RequireInput(!flags.out.empty(), "--out", "expected the dataset directory");
  RequireInput(flags.truth.empty() || flags.truth.size() == 1 ||
                   flags.truth.size() == flags.runs.size(),
               "--truth", "expected one map for all runs or one per run");
  RequireInput(!(flags.no_truth && !flags.truth.empty()), "--no-truth",
               "cannot be combined with --truth");
  const mapping::ShardSpec shard =
      flags.shard.empty() ? mapping::ShardSpec{} : mapping::ParseShardSpec(flags.shard, "--shard");
  mapping::DatasetOptions options;
  options.patches.augmentations = flags.augment;
  options.patches.seed = flags.seed;
  options.test_fraction = flags.test_fraction;
  options.split_by = mapping::ParseSplitBy(flags.split_by, "--split-by");
  options.threads = flags.threads;
  options.stop_after_pairs = flags.max_pairs;
  std::string error;
  RequireInput(options.IsValid(&error), "dataset options", error);

  std::unique_ptr<ConstructionLibrary> library;
  if (!flags.no_truth && flags.truth.empty()) {
    library = std::make_unique<ConstructionLibrary>(config::LoadBundledConstructionLibrary());
  }
  // Runs are mapped in parallel, each by one thread; the results go to their own slots.
  std::vector<mapping::DatasetRun> runs(flags.runs.size());
  {
    Progress progress("dataset: mapping runs", flags.runs.size());
    std::atomic<size_t> next{0};
    std::exception_ptr failure;
    std::mutex failure_mutex;
    auto work = [&] {
      for (size_t i = next++; i < runs.size(); i = next++) {
        try {
          runs[i] = BuildRun(flags.runs[i], flags, i, library.get());
        } catch (...) {
          std::lock_guard<std::mutex> lock(failure_mutex);
          if (!failure) failure = std::current_exception();
        }
        progress.Advance();
      }
    };
    std::vector<std::thread> workers;
    for (int t = 0; t < std::min<int>(flags.threads, static_cast<int>(runs.size())); ++t) {
      workers.emplace_back(work);
    }
    for (std::thread& w : workers) w.join();
    if (failure) std::rethrow_exception(failure);
  }
  if (flags.target_pairs > 0) {
    options.patches.augmentations = mapping::AugmentationsForPairs(runs, options, flags.target_pairs);
    MM_LOG_INFO("--target-pairs {}: {} augmented copies per tile", flags.target_pairs,
                options.patches.augmentations);
  }
  Progress progress("dataset " + shard.ToString() + ": pairs",
                    mapping::DatasetPairsInShard(runs, options, shard));
  const mapping::DatasetResult result = mapping::WriteDataset(runs, flags.out, options, shard, &progress);
  progress.Finish();
  MM_LOG_INFO("{}: {}", flags.out, result.ToString());
  if (!result.complete) {
    MM_LOG_WARN("{}: incomplete (stopped after --max-pairs); run the same command again to "
                "continue", flags.out);
  } else if (!shard.Whole()) {
    MM_LOG_INFO("{}: shard {} done; after all {} shards run `millimap dataset --merge {}`",
                flags.out, shard.ToString(), shard.count, flags.out);
  }
}

}  // namespace

void AddDatasetCommand(CLI::App& app, CommandContext& /*context*/) {
  auto flags = std::make_shared<DatasetFlags>();
  CLI::App* cmd = app.add_subcommand(
      "dataset", "Write a pix2pixHD training set (radar+trajectory -> lidar, + truth) from runs");
  cmd->add_option("--runs", flags->runs, "Recording directories");
  cmd->add_option("--out", flags->out, "Dataset directory");
  cmd->add_option("--shard", flags->shard, "Write only part k/N (1 <= k <= N) of the pairs");
  cmd->add_option("--merge", flags->merge, "Merge the shard manifests of dataset DS");
  cmd->add_option("--augment", flags->augment, "Augmented copies per tile (default 3)");
  cmd->add_option("--target-pairs", flags->target_pairs,
                  "Choose --augment to give at least this many pairs (e.g. 12000)");
  cmd->add_option("--seed", flags->seed, "Seed of augmentation and split (default 1)");
  cmd->add_option("--test-fraction", flags->test_fraction, "Fraction in the test split (0.1)");
  cmd->add_option("--split-by", flags->split_by, "Split unit: tile (default) or run");
  cmd->add_option("--poses", flags->poses, "Poses for the maps: odom (default) or truth");
  cmd->add_option("--truth", flags->truth, "True map(s) (ROS map YAML) instead of the scenes");
  cmd->add_flag("--no-truth", flags->no_truth, "Write no truth images");
  cmd->add_option("--resolution", flags->resolution, "Cell size, m (default 0.1)");
  cmd->add_option("--radius", flags->radius, "Radar sensing radius, m (default 6)");
  cmd->add_option("--threads", flags->threads, "Worker threads (default 2)");
  cmd->add_option("--max-pairs", flags->max_pairs, "Stop after writing this many pairs");
  cmd->callback([flags] { RunDataset(*flags); });
}

}  // namespace millimap::tools
