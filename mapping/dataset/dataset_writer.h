#pragma once
// Writes a pix2pixHD-style aligned dataset from runs (mapping/dataset/dataset_run.h):
//
//   DS/dataset.yaml                      the parameters and runs (identical for every shard)
//   DS/train_A/NAME.png, DS/test_A/...   input: RGB, R radar, G trajectory, B radar hits
//                                        (pair_images.h)
//   DS/train_B/NAME.png, DS/test_B/...   target: grey lidar map
//   DS/train_truth/NAME.png, test_truth/ grey true map (when the runs have truth)
//   DS/manifest.csv                      one row per pair (manifest.h); the dataset is complete
//                                        when it exists
//
// Pairs: every run's TrainingWindows (64 px tiles, 50 % overlap, each followed by its seeded
// augmented copies; mapping/patches.h), runs in the order given; pair g in that order is named
// "<run>_t<tile, 5 digits>_a<copy, 3 digits>.png" (copy 0 is the unaugmented tile). A run's
// augmentation seed is derived from the dataset seed and the run's name.
//
// Shards: job k/N writes the pairs with g mod N = k - 1 and manifest-k-of-N.csv;
// MergeShardManifests then gives the same tree, byte for byte, as one unsharded job.
//
// Resuming: every file is written atomically (temporary + rename), a pair's A image last; a
// pair whose files all exist is skipped. A restarted job (same parameters; a dataset.yaml of
// other parameters is an InputError) therefore continues where it stopped. Temporaries left by
// a killed process (hidden ".NAME.tmp<pid>.png" of a pid no longer alive) are removed. While a
// job runs, journal.txt (or journal-k-of-N.txt) says how many of its pairs are complete; it is
// removed when the job's manifest is written.
//
// Output bytes depend on the runs and options only, not on the thread count.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "mapping/dataset/dataset_run.h"
#include "mapping/dataset/dataset_split.h"
#include "mapping/dataset/shard_spec.h"
#include "mapping/patches.h"

namespace millimap {
class Progress;
}

namespace millimap::mapping {

struct DatasetOptions {
  // Tiles and augmentation: size px (64), overlap (0.5), augmentations = augmented copies per
  // tile, rotate, max_shift px, seed (the dataset seed).
  PatchOptions patches;
  double test_fraction = 0.1;      // fraction of split units (tiles or runs) in the test split
  SplitBy split_by = SplitBy::kTile;  // what the split hashes: a tile (with its copies) or a run
  int threads = 2;                 // worker threads; the output does not depend on it
  // Test hook and partial runs: stop after writing this many pairs (0 = no limit); the job is
  // then incomplete (no manifest), as if killed.
  size_t stop_after_pairs = 0;

  bool IsValid(std::string* error) const;  // error names the key
};

struct DatasetResult {
  size_t pairs_total = 0;    // pairs in the whole dataset
  size_t pairs_in_shard = 0; // pairs this job is responsible for
  size_t pairs_written = 0;  // written by this job now
  size_t pairs_skipped = 0;  // complete from an earlier, interrupted job
  bool complete = false;     // this job's manifest was written
  std::string ToString() const;
};

// The name of pair `window` of a run: "<run>_t<tile>_a<copy>.png".
std::string PairFileName(const std::string& run, size_t window, int augmentations);

// The number of pairs job `shard` writes (for a Progress total); InputError for invalid options.
size_t DatasetPairsInShard(const std::vector<DatasetRun>& runs, const DatasetOptions& options,
                           const ShardSpec& shard = {});

// The fewest augmented copies per tile that give at least `target_pairs` pairs from `runs`
// with options.patches (its augmentations ignored): ceil(target / tiles) - 1, at least 0.
int AugmentationsForPairs(const std::vector<DatasetRun>& runs, const DatasetOptions& options,
                          size_t target_pairs);

// Writes (or continues) job `shard` of the dataset in `dir`. Throws InputError for invalid
// options, no runs, duplicate or unsafe run names, layers of different sizes, or a `dir` holding
// a dataset of other parameters. `progress`, when given, advances once per pair of the shard.
DatasetResult WriteDataset(const std::vector<DatasetRun>& runs, const std::string& dir,
                           const DatasetOptions& options, const ShardSpec& shard = {},
                           Progress* progress = nullptr);

}  // namespace millimap::mapping
