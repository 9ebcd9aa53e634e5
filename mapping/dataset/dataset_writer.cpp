#include "mapping/dataset/dataset_writer.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "mapping/dataset/manifest.h"
#include "mapping/dataset/pair_images.h"
#include "sim/core/atomic_file.h"
#include "sim/core/error.h"
#include "sim/core/image_io.h"
#include "sim/core/number_text.h"
#include "sim/core/parallel_for.h"
#include "sim/core/progress.h"
#include "sim/core/random.h"

namespace millimap::mapping {
namespace fs = std::filesystem;

bool DatasetOptions::IsValid(std::string* error) const {
  auto fail = [error](const std::string& what) {
    if (error != nullptr) *error = what;
    return false;
  };
  std::string patch_error;
  if (!patches.IsValid(&patch_error)) return fail("patches." + patch_error);
  if (!(test_fraction >= 0 && test_fraction <= 1)) {
    return fail("test_fraction: expected a fraction in [0, 1]");
  }
  if (threads < 1) return fail("threads: expected 1 or more");
  return true;
}

std::string DatasetResult::ToString() const {
  std::ostringstream s;
  s << "DatasetResult{" << pairs_total << " pairs in all, " << pairs_in_shard << " in this job, "
    << pairs_written << " written, " << pairs_skipped << " already complete, "
    << (complete ? "complete" : "incomplete") << "}";
  return s.str();
}

std::string PairFileName(const std::string& run, size_t window, int augmentations) {
  const size_t per_tile = static_cast<size_t>(augmentations) + 1;
  char suffix[96];
  std::snprintf(suffix, sizeof(suffix), "_t%05zu_a%03zu.png", window / per_tile, window % per_tile);
  return run + suffix;
}

namespace {

constexpr const char* kSplits[2] = {"train", "test"};

// One pair of the whole dataset, in the global order.
struct PairPlan {
  size_t run = 0;
  PatchWindow window;
  ManifestRow row;
};

std::string Quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// dataset.yaml: everything the pairs depend on, nothing about the shard or the machine.
std::string DatasetYaml(const std::vector<DatasetRun>& runs, const DatasetOptions& o,
                        const std::vector<size_t>& pairs_per_run) {
  std::ostringstream s;
  s << "format: millimap-dataset\nversion: 1\n"
    << "layout: pix2pixHD aligned  # train_A test_A: input RGB (R radar, G trajectory, "
       "B radar hits); train_B test_B: lidar map; train_truth test_truth: true map\n"
    << "patch_size_px: " << o.patches.size << "\n"
    << "overlap: " << FormatNumber(o.patches.overlap) << "\n"
    << "augmentations_per_tile: " << o.patches.augmentations << "\n"
    << "rotate: " << (o.patches.rotate ? "true" : "false") << "\n"
    << "max_shift_px: " << o.patches.max_shift << "\n"
    << "seed: " << o.patches.seed << "\n"
    << "test_fraction: " << FormatNumber(o.test_fraction) << "\n"
    << "split_by: " << ToString(o.split_by) << "\n"
    << "runs:\n";
  for (size_t i = 0; i < runs.size(); ++i) {
    const DatasetRun& r = runs[i];
    s << "  - {name: " << Quoted(r.name) << ", scene: " << Quoted(r.scene) << ", floor: " << r.floor
      << ", smoke_extinction_per_m: " << FormatNumber(r.smoke_extinction_per_m)
      << ", seed: " << r.seed << ", width_px: " << r.lidar.width()
      << ", height_px: " << r.lidar.height()
      << ", resolution_m: " << FormatNumber(r.lidar.resolution) << ", origin: ["
      << FormatNumber(r.lidar.origin.x()) << ", " << FormatNumber(r.lidar.origin.y()) << ", "
      << FormatNumber(r.lidar.origin.z()) << "], truth: " << (r.truth.empty() ? "false" : "true")
      << (r.truth.empty() ? "" : ", truth_region: " + ToString(r.truth_region))
      << ", lidar_region: " << ToString(r.lidar_region) << ", pairs: " << pairs_per_run[i] << "}\n";
  }
  return s.str();
}

void CheckRun(const DatasetRun& run, std::set<std::string>* names) {
  const std::string where = "dataset run '" + run.name + "'";
  RequireInput(!run.name.empty(), "dataset run", "expected a run name");
  for (const char c : run.name) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '.' || c == '-';
    RequireInput(ok && run.name[0] != '.', where,
                 "expected a name of [A-Za-z0-9_.-], not starting with '.'");
  }
  RequireInput(names->insert(run.name).second, where,
               "two runs have this name; file names would collide (rename a run directory)");
  const cv::Size size = run.lidar.image.size();
  auto check = [&](const cv::Mat& layer, const char* name) {
    RequireInput(layer.type() == CV_8UC1 && layer.size() == size, where,
                 std::string("expected the ") + name + " layer as CV_8UC1 of the lidar map's size");
  };
  RequireInput(!run.lidar.image.empty(), where, "empty lidar map");
  check(run.radar.image, "radar");
  check(run.trajectory, "trajectory");
  check(run.radar_hits, "radar hits");
  if (!run.truth.empty()) check(run.truth, "truth");
}

bool FileExists(const fs::path& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

// Cuts and writes the pair's images, truth and B first and A last.
void WritePair(const DatasetRun& run, const PairPlan& pair, const fs::path& dir) {
  const std::string& split = pair.row.split;
  const std::string& file = pair.row.file;
  if (!run.truth.empty()) {
    WriteFileAtomic((dir / (split + "_truth") / file).string(),
                    EncodePng(CutPatch(run.truth, pair.window, kUnknownPixel)));
  }
  WriteFileAtomic((dir / (split + "_B") / file).string(),
                  EncodePng(CutPatch(run.lidar.image, pair.window, kUnknownPixel)));
  const cv::Mat radar = CutPatch(run.radar.image, pair.window, kUnknownPixel);
  const cv::Mat trajectory = CutPatch(run.trajectory, pair.window, 0);
  const cv::Mat hits = CutPatch(run.radar_hits, pair.window, 0);
  WriteFileAtomic((dir / (split + "_A") / file).string(),
                  EncodePng(InputImage(radar, trajectory, hits)));
}

bool PairComplete(const DatasetRun& run, const PairPlan& pair, const fs::path& dir) {
  const std::string& split = pair.row.split;
  const std::string& file = pair.row.file;
  return FileExists(dir / (split + "_A") / file) && FileExists(dir / (split + "_B") / file) &&
         (run.truth.empty() || FileExists(dir / (split + "_truth") / file));
}

}  // namespace

size_t DatasetPairsInShard(const std::vector<DatasetRun>& runs, const DatasetOptions& options,
                           const ShardSpec& shard) {
  std::string error;
  RequireInput(options.IsValid(&error), "dataset options", error);
  size_t total = 0;
  for (const DatasetRun& run : runs) {
    total += TrainingWindows(run.lidar.image.size(), options.patches).size();
  }
  // Shard k holds the pairs g = k - 1, k - 1 + N, ... below the total.
  const size_t k = static_cast<size_t>(shard.index), n = static_cast<size_t>(shard.count);
  return total >= k ? (total - k + n) / n : 0;
}

int AugmentationsForPairs(const std::vector<DatasetRun>& runs, const DatasetOptions& options,
                          size_t target_pairs) {
  PatchOptions tiles_only = options.patches;
  tiles_only.augmentations = 0;
  size_t tiles = 0;
  for (const DatasetRun& run : runs)
    tiles += TrainingWindows(run.lidar.image.size(), tiles_only).size();
  RequireInput(tiles > 0, "dataset", "the runs give no tiles");
  const size_t copies = (target_pairs + tiles - 1) / tiles;  // windows per tile
  return static_cast<int>(copies > 0 ? copies - 1 : 0);
}

DatasetResult WriteDataset(const std::vector<DatasetRun>& runs, const std::string& dir_name,
                           const DatasetOptions& options, const ShardSpec& shard,
                           Progress* progress) {
  std::string error;
  RequireInput(options.IsValid(&error), "dataset options", error);
  RequireInput(shard.count >= 1 && shard.index >= 1 && shard.index <= shard.count, "dataset shard",
               "expected k/N with 1 <= k <= N, got " + shard.ToString());
  RequireInput(!runs.empty(), "dataset", "expected at least one run");
  std::set<std::string> names;
  for (const DatasetRun& run : runs) CheckRun(run, &names);
  const fs::path dir(dir_name);

  // The whole plan, in the global order.
  std::vector<PairPlan> plan;
  std::vector<size_t> pairs_per_run;
  for (size_t r = 0; r < runs.size(); ++r) {
    const DatasetRun& run = runs[r];
    PatchOptions patch_options = options.patches;
    uint64_t run_seed = options.patches.seed ^ StableHash(run.name);
    patch_options.seed = SplitMix64(run_seed);
    const std::vector<PatchWindow> windows = TrainingWindows(run.lidar.image.size(), patch_options);
    const size_t per_tile = static_cast<size_t>(options.patches.augmentations) + 1;
    for (size_t w = 0; w < windows.size(); ++w) {
      PairPlan p;
      p.run = r;
      p.window = windows[w];
      const Eigen::Vector3d pose =
          WindowCentrePose(run.lidar, p.window.col, p.window.row, p.window.size, p.window.yaw);
      p.row.scene = run.scene;
      p.row.floor = run.floor;
      p.row.pose_x = pose.x();
      p.row.pose_y = pose.y();
      p.row.pose_yaw = pose.z();
      p.row.smoke = run.smoke_extinction_per_m;
      p.row.seed = run.seed;
      const bool test = IsTest(options.patches.seed, run.name, w / per_tile, options.split_by,
                               options.test_fraction);
      p.row.split = kSplits[test ? 1 : 0];
      p.row.file = PairFileName(run.name, w, options.patches.augmentations);
      plan.push_back(std::move(p));
    }
    pairs_per_run.push_back(windows.size());
  }

  // Parameters: written once, identical for every shard; a different one is another dataset.
  CreateDirectories(dir.string());
  const std::string yaml = DatasetYaml(runs, options, pairs_per_run);
  const fs::path yaml_path = dir / "dataset.yaml";
  if (FileExists(yaml_path)) {
    std::ifstream in(yaml_path, std::ios::binary);
    std::ostringstream existing;
    existing << in.rdbuf();
    RequireInput(existing.str() == yaml, yaml_path.string(),
                 "this folder holds a dataset of other runs or parameters; use an empty folder");
  } else {
    WriteFileAtomic(yaml_path.string(), yaml);
  }
  bool any_truth = false;
  for (const DatasetRun& run : runs) any_truth = any_truth || !run.truth.empty();
  for (const char* split : kSplits) {
    for (const char* kind : {"_A", "_B", "_truth"}) {
      if (std::string(kind) == "_truth" && !any_truth) continue;
      CreateDirectories((dir / (std::string(split) + kind)).string());
      RemoveStaleTemporaries((dir / (std::string(split) + kind)).string());
    }
  }
  RemoveStaleTemporaries(dir.string());

  std::vector<size_t> mine;
  for (size_t g = 0; g < plan.size(); ++g) {
    if (shard.Contains(g)) mine.push_back(g);
  }
  DatasetResult result;
  result.pairs_total = plan.size();
  result.pairs_in_shard = mine.size();
  const fs::path journal =
      dir / (shard.Whole() ? std::string("journal.txt")
                           : "journal-" + std::to_string(shard.index) + "-of-" +
                                 std::to_string(shard.count) + ".txt");
  const fs::path manifest =
      dir / (shard.Whole() ? std::string(kManifestFile) : shard.ManifestName());

  // Pairs go to the threads in order; each pair's files depend on the pair only.
  std::atomic<size_t> written{0}, skipped{0}, reserved{0};
  std::atomic<bool> stop{false};
  auto write_journal = [&] {
    std::ostringstream s;
    s << "job " << shard.ToString() << "\npairs_in_job " << mine.size() << "\npairs_complete "
      << (written + skipped) << "\n";
    WriteFileAtomic(journal.string(), s.str());
  };
  write_journal();
  // The journal is rewritten about once a second until the pairs are written.
  std::mutex done_mutex;
  std::condition_variable done_cv;
  bool done = false;
  std::thread journal_thread([&] {
    std::unique_lock<std::mutex> lock(done_mutex);
    while (!done_cv.wait_for(lock, std::chrono::seconds(1), [&] { return done; })) {
      try {
        write_journal();
      } catch (const std::exception&) {
        // A failed journal update is not fatal: the pairs' files are what counts.
      }
    }
  });
  auto stop_journal = [&] {
    {
      std::lock_guard<std::mutex> lock(done_mutex);
      done = true;
    }
    done_cv.notify_all();
    journal_thread.join();
  };
  try {
    ParallelFor(0, mine.size(), options.threads, [&](size_t i) {
      if (stop) return;
      const PairPlan& pair = plan[mine[i]];
      const DatasetRun& run = runs[pair.run];
      if (PairComplete(run, pair, dir)) {
        ++skipped;
      } else {
        if (options.stop_after_pairs > 0 && reserved++ >= options.stop_after_pairs) {
          stop = true;
          return;
        }
        WritePair(run, pair, dir);
        ++written;
      }
      if (progress != nullptr) progress->Advance();
    });
  } catch (...) {
    stop_journal();
    throw;
  }
  stop_journal();
  result.pairs_written = written;
  result.pairs_skipped = skipped;
  write_journal();
  if (written + skipped < mine.size()) return result;  // stopped early: resumable

  std::vector<ManifestRow> rows;
  rows.reserve(mine.size());
  for (const size_t g : mine) rows.push_back(plan[g].row);
  WriteFileAtomic(manifest.string(), ManifestText(rows));
  fs::remove(journal);
  result.complete = true;
  return result;
}

}  // namespace millimap::mapping
