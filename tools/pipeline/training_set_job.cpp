#include "tools/pipeline/training_set_job.h"

#include <spdlog/fmt/fmt.h>

#include <chrono>

#include "sim/core/error.h"
#include "sim/core/log.h"
#include "sim/core/progress.h"
#include "tools/config/scene_truth.h"

namespace millimap::pipeline {
namespace {

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Per run: the lidar target against the truth, and the odometry's drift; a warning for each
// run mapped with odometry that drifted past the tolerance (its pairs do not line up).
void ReportRunAgreement(const std::vector<mapping::DatasetRun>& runs, mapping::PoseSource poses,
                        const mapping::DriftTolerance& tolerance) {
  double iou_sum = 0;
  size_t with_truth = 0, drifted = 0;
  for (const mapping::DatasetRun& run : runs) {
    std::string agreement = "no truth";
    if (run.lidar_agreement) {
      agreement = fmt::format("occupied IoU {:.3f} (visible faces), Chamfer {:.3f} m",
                              run.lidar_agreement->iou_occupied, run.lidar_agreement->chamfer_m);
      iou_sum += run.lidar_agreement->iou_occupied;
      ++with_truth;
    }
    MM_LOG_INFO("{}: lidar vs truth ({} poses): {}; odometry drift {}", run.name,
                mapping::ToString(poses), agreement, run.odometry_drift.ToString());
    if (poses == mapping::PoseSource::kOdometry &&
        mapping::DriftExceeds(run.odometry_drift, tolerance)) {
      ++drifted;
      MM_LOG_WARN(
          "{}: odometry drifted {} from the true poses (tolerance {} m, {} deg): its "
          "radar and lidar maps do not line up with the truth; use --poses truth or a "
          "run with better odometry",
          run.name, run.odometry_drift.ToString(), tolerance.position_m, tolerance.heading_deg);
    }
  }
  if (with_truth > 0) {
    MM_LOG_INFO(
        "lidar vs truth over {} runs: mean occupied IoU {:.3f}; {} runs past the drift "
        "tolerance",
        with_truth, iou_sum / with_truth, drifted);
  }
}

}  // namespace

TrainingSet WriteTrainingSet(const TrainingSetOptions& o) {
  RequireInput(!o.runs.empty(), "--runs", "expected one or more run directories");
  RequireInput(!o.out.empty(), "--out", "expected the dataset directory");
  std::string error;
  RequireInput(o.dataset.IsValid(&error), "dataset options", error);
  RequireInput(o.drift.IsValid(&error), "dataset options", error);
  TrainingSet set;
  auto start = std::chrono::steady_clock::now();
  set.runs = mapping::BuildDatasetRuns(o.runs, o.mapping, config::DatasetSceneTruth());
  set.map_s = SecondsSince(start);
  ReportRunAgreement(set.runs, o.mapping.poses, o.drift);

  start = std::chrono::steady_clock::now();
  mapping::DatasetOptions options = o.dataset;
  if (o.target_pairs > 0) {
    options.patches.augmentations =
        mapping::AugmentationsForPairs(set.runs, options, o.target_pairs);
    MM_LOG_INFO("{} target pairs: {} augmented copies per tile", o.target_pairs,
                options.patches.augmentations);
  }
  set.augmentations = options.patches.augmentations;
  Progress progress(o.label + " " + o.shard.ToString() + ": pairs",
                    mapping::DatasetPairsInShard(set.runs, options, o.shard));
  set.result = mapping::WriteDataset(set.runs, o.out, options, o.shard, &progress);
  progress.Finish();
  set.write_s = SecondsSince(start);
  MM_LOG_INFO("{}: {}", o.out, set.result.ToString());
  LogDatasetCompletion(o.out, set.result.complete, o.shard);
  return set;
}

void LogDatasetCompletion(const std::string& out, bool complete, const mapping::ShardSpec& shard) {
  if (!complete) {
    MM_LOG_WARN(
        "{}: incomplete (stopped after --max-pairs); run the same command again to "
        "continue",
        out);
  } else if (!shard.Whole()) {
    MM_LOG_INFO("{}: shard {} done; after all {} shards run `millimap dataset --merge {}`", out,
                shard.ToString(), shard.count, out);
  }
}

}  // namespace millimap::pipeline
