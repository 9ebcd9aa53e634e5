#include "tools/pipeline/radarhd_set_job.h"

#include "sim/core/error.h"
#include "sim/core/log.h"
#include "sim/core/progress.h"
#include "tools/pipeline/training_set_job.h"

namespace millimap::pipeline {

mapping::RadarhdDatasetResult WriteRadarhdSet(const RadarhdSetOptions& o) {
  RequireInput(!o.runs.empty(), "--runs", "expected one or more run directories");
  RequireInput(!o.out.empty(), "--out", "expected the dataset directory");
  std::string error;
  RequireInput(o.dataset.IsValid(&error), "dataset options", error);
  std::vector<std::string> all = o.runs;
  all.insert(all.end(), o.dataset.test_runs.begin(), o.dataset.test_runs.end());
  Progress progress("dataset " + o.shard.ToString() + ": RadarHD pairs",
                    mapping::RadarhdPairsInShard(all, o.shard));
  const mapping::RadarhdDatasetResult result =
      mapping::WriteRadarhdDataset(o.runs, o.out, o.dataset, o.shard, &progress);
  progress.Finish();
  MM_LOG_INFO("{}: {}", o.out, result.ToString());
  LogDatasetCompletion(o.out, result.complete, o.shard);
  return result;
}

RadarhdSetStatistics MeasureRadarhdSet(const std::string& dataset, const std::string& split,
                                       int every) {
  RadarhdSetStatistics s;
  s.simulated = mapping::MeasureRadarhdStatistics(dataset, split, every);
  s.real = mapping::RealRadarhdStatistics();
  s.table = mapping::CompareRadarhdStatistics(s.simulated, s.real);
  return s;
}

}  // namespace millimap::pipeline
