#pragma once
// <stream>/index.txt: one line per frame file, line i for <stream>/<i as %06d>.bin:
//   time records            (radar, lidar: points in the frame)
//   time records label      (profiles: bins, and the class name of the surface faced)
// Times are shortest round-trip decimals, so they read back bit-exactly.

#include <string>
#include <vector>

#include "sim/recording/recording.h"

namespace millimap {

struct IndexEntry {
  double time = 0;                              // s
  size_t records = 0;                           // points (radar, lidar) or bins (profiles)
  SemanticClass label = SemanticClass::kOther;  // profiles only
};

std::string FormatIndex(const std::vector<IndexEntry>& entries, bool with_label);

// Parses index text; errors are InputErrors "file:line: ..." (wrong column count, a bad number,
// an unknown label, times going back). `min_entries` lines are required, and exactly that many
// when `exact` (a complete recording); an incomplete one may list frames beyond its header.
std::vector<IndexEntry> ParseIndex(const std::string& text, const std::string& file,
                                   bool with_label, size_t min_entries, bool exact);

}  // namespace millimap
