#pragma once
// The edges between the spaces of a FloorLayout: every maximal straight piece of boundary with
// the same space on either side. These are where walls (or nothing, between corridor pieces) go.

#include <vector>

#include "sim/scene/generator/floor_layout.h"

namespace millimap {

struct SharedEdge {
  bool vertical = false;  // true: along x = at, from y = lo to y = hi; else along y = at
  int at = 0;             // cm
  int lo = 0, hi = 0;     // cm, lo < hi
  int below = -1;         // space on the low side (smaller x or y); -1: outside the interior
  int above = -1;         // space on the high side; -1: outside

  int Length() const { return hi - lo; }
  // The space on the other side from `space`.
  int Other(int space) const { return space == below ? above : below; }
};

// All edges of the layout, vertical ones first, each sorted by (at, lo). Deterministic.
std::vector<SharedEdge> ExtractSharedEdges(const FloorLayout& layout);

// Checks that the spaces tile `layout.interior` exactly (no overlap, no gap, none outside).
// Returns "" when they do, else what is wrong.
std::string CheckTiling(const FloorLayout& layout);

}  // namespace millimap
