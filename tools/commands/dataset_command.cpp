// `millimap dataset`: a pix2pixHD aligned training set from recorded runs
// (mapping/dataset/dataset_writer.h; layout and formats in mapping/dataset/README.md).
//
//   millimap dataset --runs RUN... --out DS [--shard k/N] [--augment N | --target-pairs P]
//                    [--seed S] [--test-fraction F] [--split-by tile|run] [--poses odom|truth]
//                    [--truth MAP.yaml...] [--no-truth] [--truth-region whole|radar|radar-fov]
//                    [--lidar-region whole|radar|radar-fov]
//                    [--resolution 0.1] [--radius 6] [--threads 2] [--max-drift 0.2]
//                    [--max-drift-deg 2]
//                    [--max-pairs N]
//   millimap dataset --merge DS       (after the N jobs of a sharded dataset)
//   millimap dataset --format radarhd --runs RUN... [--test-runs RUN...] --out DS [--shard k/N]
//                    [--split auto|train|test] [--test-fraction F] [--seed S]
//                    [--first-trajectory N] [--threads 2] [--max-pairs N]
//   millimap dataset --stats DS [--stats-split train] [--every 1] [--json]
//
// --format radarhd writes RadarHD's per-frame layout from runs simulated with
// configs/radar/radarhd.yaml; --stats measures a RadarHD-layout set's statistics against those
// of RadarHD's real training split (tools/pipeline/radarhd_set_job.h, both).
//
// The pix2pixHD set is written by tools/pipeline/training_set_job.h: per run the radar map and
// trajectory (input A), the lidar map (target B), both with the chosen poses, and the true map;
// the log reports each run's lidar map against the truth and its odometry drift, and warns when
// the drift passes --max-drift / --max-drift-deg (mapping/dataset/run_agreement.h).

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "mapping/dataset/dataset_runs.h"
#include "mapping/dataset/dataset_writer.h"
#include "mapping/dataset/manifest.h"
#include "mapping/recording_mapper.h"
#include "sim/core/error.h"
#include "sim/core/json.h"
#include "sim/core/log.h"
#include "tools/commands/commands.h"
#include "tools/commands/shared_flags.h"
#include "tools/pipeline/radarhd_set_job.h"
#include "tools/pipeline/training_set_job.h"

namespace millimap::tools {
namespace {

struct DatasetFlags {
  std::vector<std::string> runs, truth, test_runs;
  std::string out, shard, merge, poses = "odom", split_by = "tile", truth_region = "whole";
  std::string lidar_region = "whole";
  std::string format = "pix2pixhd", split = "auto", stats, stats_split = "train";
  long first_trajectory = 1;
  int every = 1;
  bool json = false;
  int augment = 3;
  size_t target_pairs = 0;
  uint64_t seed = 1;
  double test_fraction = 0.1;
  double resolution = 0.1;
  double radius = 6.0;
  mapping::DriftTolerance drift;
  int threads = 2;
  size_t max_pairs = 0;
  bool no_truth = false;
  bool allow_incomplete = false;
};

void PrintRadarhdStats(const DatasetFlags& flags, const pipeline::RadarhdSetStatistics& s) {
  if (flags.json) {
    std::printf("%s\n", JsonLine(Json{{"dataset", flags.stats},
                                      {"split", flags.stats_split},
                                      {"simulated", s.simulated.ToJson()},
                                      {"real", s.real.ToJson()}})
                            .c_str());
    return;
  }
  std::printf("%s/%s: %zu pairs against RadarHD's real training split (%zu pairs)\n\n%s",
              flags.stats.c_str(), flags.stats_split.c_str(), s.simulated.pairs, s.real.pairs,
              s.table.c_str());
}

mapping::ShardSpec ShardOf(const DatasetFlags& flags) {
  return flags.shard.empty() ? mapping::ShardSpec{}
                             : mapping::ParseShardSpec(flags.shard, "--shard");
}

pipeline::RadarhdSetOptions RadarhdSetOf(const DatasetFlags& flags) {
  pipeline::RadarhdSetOptions o;
  o.runs = flags.runs;
  o.out = flags.out;
  o.shard = ShardOf(flags);
  o.dataset.split = flags.split;
  o.dataset.test_runs = flags.test_runs;
  o.dataset.incomplete = AllowIncomplete(flags.allow_incomplete);
  o.dataset.test_fraction = flags.test_fraction;
  o.dataset.seed = flags.seed;
  o.dataset.first_trajectory = flags.first_trajectory;
  o.dataset.threads = flags.threads;
  o.dataset.stop_after_pairs = flags.max_pairs;
  return o;
}

pipeline::TrainingSetOptions TrainingSetOf(const DatasetFlags& flags) {
  pipeline::TrainingSetOptions o;
  o.runs = flags.runs;
  o.out = flags.out;
  o.shard = ShardOf(flags);
  o.dataset.patches.augmentations = flags.augment;
  o.dataset.patches.seed = flags.seed;
  o.dataset.test_fraction = flags.test_fraction;
  o.dataset.split_by = mapping::ParseSplitBy(flags.split_by, "--split-by");
  o.dataset.threads = flags.threads;
  o.dataset.stop_after_pairs = flags.max_pairs;
  o.target_pairs = flags.target_pairs;
  o.mapping.poses = mapping::ParsePoseSource(flags.poses, "--poses");
  o.mapping.resolution = flags.resolution;
  o.mapping.radar_radius = flags.radius;
  o.mapping.truth = flags.truth;
  o.mapping.no_truth = flags.no_truth;
  o.mapping.truth_region = mapping::ParseLayerRegion(flags.truth_region, "--truth-region");
  o.mapping.lidar_region = mapping::ParseLayerRegion(flags.lidar_region, "--lidar-region");
  o.mapping.threads = flags.threads;
  o.mapping.incomplete = AllowIncomplete(flags.allow_incomplete);
  o.drift = flags.drift;
  return o;
}

void RunDataset(const DatasetFlags& flags) {
  if (!flags.stats.empty()) {
    RequireInput(flags.runs.empty() && flags.out.empty(), "--stats",
                 "expected --stats DS alone, without --runs or --out");
    PrintRadarhdStats(flags,
                      pipeline::MeasureRadarhdSet(flags.stats, flags.stats_split, flags.every));
    return;
  }
  RequireInput(flags.format == "pix2pixhd" || flags.format == "radarhd", "--format",
               "expected pix2pixhd or radarhd, got '" + flags.format + "'");
  if (flags.format == "radarhd" && flags.merge.empty()) {
    pipeline::WriteRadarhdSet(RadarhdSetOf(flags));
    return;
  }
  if (!flags.merge.empty()) {
    RequireInput(flags.runs.empty() && flags.out.empty(), "--merge",
                 "expected --merge DS alone, without --runs or --out");
    const size_t rows = mapping::MergeShardManifests(flags.merge);
    MM_LOG_INFO("{}: merged {} manifest rows into {}", flags.merge, rows, mapping::kManifestFile);
    return;
  }
  pipeline::WriteTrainingSet(TrainingSetOf(flags));
}

}  // namespace

void AddDatasetCommand(CLI::App& app, CommandContext& /*context*/) {
  auto flags = std::make_shared<DatasetFlags>();
  CLI::App* cmd = app.add_subcommand(
      "dataset",
      "Write a training set from runs: pix2pixHD map patches (radar+trajectory -> lidar, + truth) "
      "or RadarHD's per-frame pairs");
  cmd->add_option("--runs", flags->runs, "Recording directories");
  cmd->add_option("--format", flags->format,
                  "pix2pixhd (map patches, default) or radarhd (per-frame radar images and lidar "
                  "labels, RadarHD's layout)");
  cmd->add_option("--split", flags->split,
                  "radarhd: auto (runs drawn for the test split by --test-fraction), train or "
                  "test (every run there)");
  cmd->add_option("--test-runs", flags->test_runs,
                  "radarhd: runs for the test split (held-out floors), after --runs");
  cmd->add_option("--first-trajectory", flags->first_trajectory,
                  "radarhd: trajectory id of the first run (the others follow, default 1)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--stats", flags->stats,
                  "Measure RadarHD-layout dataset DS against RadarHD's real training split");
  cmd->add_option("--stats-split", flags->stats_split, "With --stats: the split (train)");
  cmd->add_option("--every", flags->every, "With --stats: every n-th pair (1)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--json", flags->json, "With --stats: print one JSON object");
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
  cmd->add_option("--truth-region", flags->truth_region,
                  "The truth images: whole (the plan, default), radar (what the run's radar "
                  "could see of it from its true poses: seen wall faces, crossed cells free, the "
                  "rest unknown; the region `evaluate --sensor radar` scores) or radar-fov (the "
                  "plan within the radar's field of view, hidden walls included)");
  cmd->add_option("--lidar-region", flags->lidar_region,
                  "The lidar images (the target): whole (the lidar map, default), radar (the "
                  "part the radar could see from the maps' poses) or radar-fov (the lidar map "
                  "within the radar's field of view)");
  cmd->add_option("--resolution", flags->resolution, "Cell size, m (default 0.1)");
  cmd->add_option("--radius", flags->radius, "Radar sensing radius, m (default 6)");
  cmd->add_option("--max-drift", flags->drift.position_m,
                  "Warn when a run's odometry drifts farther than this from the truth, m "
                  "(default 0.2: two cells)");
  cmd->add_option("--max-drift-deg", flags->drift.heading_deg,
                  "Warn when its heading drifts more than this, deg (default 2)");
  AddThreadsFlag(cmd, &flags->threads, "Worker threads (the pairs do not depend on it)");
  cmd->add_option("--max-pairs", flags->max_pairs, "Stop after writing this many pairs");
  AddAllowIncompleteFlag(cmd, &flags->allow_incomplete);
  cmd->callback([flags] { RunDataset(*flags); });
}

}  // namespace millimap::tools
