#pragma once
// The dataset's manifest: one CSV row per pair, in the global pair order, with the header
//
//   scene,floor,pose_x,pose_y,pose_yaw,smoke,seed,split,file
//
// scene: the run's scene (double-quoted when it holds a comma, quote or newline); floor: the
// floor number; pose_x, pose_y: world position of the patch centre, m (3 decimals); pose_yaw:
// the patch's rotation, rad (6 decimals); smoke: the run's smoke extinction, 1/m (%.6g); seed:
// the run's simulation seed; split: train or test; file: the pair's file name, the same in
// <split>_A/, <split>_B/ and <split>_truth/.
//
// A sharded job k/N writes manifest-k-of-N.csv holding the rows of its pairs (g mod N = k - 1,
// in order); MergeShardManifests interleaves the N files row by row (row j of the whole comes
// from shard j mod N, row j / N there), which reproduces exactly the manifest.csv an unsharded
// run writes.

#include <string>
#include <vector>

namespace millimap::mapping {

constexpr const char* kManifestFile = "manifest.csv";

struct ManifestRow {
  std::string scene;
  int floor = 0;
  double pose_x = 0, pose_y = 0, pose_yaw = 0;  // m, m, rad
  double smoke = 0;                            // 1/m
  unsigned long long seed = 0;
  std::string split;  // "train" or "test"
  std::string file;   // e.g. "run3_t00012_a02.png"
};

// "scene,floor,pose_x,pose_y,pose_yaw,smoke,seed,split,file\n".
std::string ManifestHeader();
// One row, ending in "\n".
std::string ManifestLine(const ManifestRow& row);
// The header and the rows.
std::string ManifestText(const std::vector<ManifestRow>& rows);

// The rows of the manifest at `path` (a complete dataset's manifest.csv), fields parsed back.
// Throws InputError naming the file and line for a wrong header, a row without nine fields, a
// number that does not parse, or a split other than train and test.
std::vector<ManifestRow> ReadManifest(const std::string& path);

// Merges the shard manifests manifest-k-of-N.csv in `dir` into manifest.csv (written
// atomically) and removes them. Throws InputError naming `dir` when there are none, when they
// disagree on N, when a shard is missing (naming it), or when a file's header or row count is
// not what the shard layout implies. Returns the number of rows.
size_t MergeShardManifests(const std::string& dir);

}  // namespace millimap::mapping
