#pragma once
// Which part of a dataset one job writes: "k/N" with 1 <= k <= N (k is 1-based). Pair g (0-based,
// in the dataset's global pair order) belongs to shard k when g mod N == k - 1, so N jobs write
// disjoint parts whose union is the whole dataset, and their sizes differ by at most one.

#include <cstddef>
#include <string>

namespace millimap::mapping {

struct ShardSpec {
  int index = 1;  // k, 1-based
  int count = 1;  // N
  bool Contains(size_t pair) const { return static_cast<int>(pair % count) == index - 1; }
  bool Whole() const { return count == 1; }
  std::string ToString() const;  // "k/N"
  // The per-shard manifest file name: "manifest-k-of-N.csv".
  std::string ManifestName() const;
};

// Parses "k/N" (decimal integers, 1 <= k <= N). Throws InputError naming `where` (e.g.
// "--shard") for anything else: "3/2", "0/0", "x", "1/", "-1/2", "1/2/3".
ShardSpec ParseShardSpec(const std::string& text, const std::string& where);

}  // namespace millimap::mapping
