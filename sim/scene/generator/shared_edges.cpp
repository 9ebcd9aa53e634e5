#include "sim/scene/generator/shared_edges.h"

#include <map>
#include <set>
#include <string>

namespace millimap {
namespace {

struct Side {
  int lo, hi;  // extent along the line, cm
  int space;
  bool below;  // the space lies on the low side of the line
};

// Edges along one family of lines (vertical: lines x = const).
void ExtractFamily(const FloorLayout& layout, bool vertical, std::vector<SharedEdge>* edges) {
  std::map<int, std::vector<Side>> lines;
  for (int i = 0; i < static_cast<int>(layout.spaces.size()); ++i) {
    const CmRect& r = layout.spaces[i].rect;
    if (vertical) {
      lines[r.x0].push_back({r.y0, r.y1, i, false});
      lines[r.x1].push_back({r.y0, r.y1, i, true});
    } else {
      lines[r.y0].push_back({r.x0, r.x1, i, false});
      lines[r.y1].push_back({r.x0, r.x1, i, true});
    }
  }
  for (const auto& [at, sides] : lines) {
    std::set<int> breaks;
    for (const Side& side : sides) {
      breaks.insert(side.lo);
      breaks.insert(side.hi);
    }
    SharedEdge current;
    bool open = false;
    for (auto it = breaks.begin(); std::next(it) != breaks.end(); ++it) {
      const int lo = *it, hi = *std::next(it);
      int below = -1, above = -1;
      for (const Side& side : sides) {
        if (side.lo <= lo && side.hi >= hi) (side.below ? below : above) = side.space;
      }
      if (open && current.hi == lo && current.below == below && current.above == above) {
        current.hi = hi;
        continue;
      }
      if (open) edges->push_back(current);
      open = below >= 0 || above >= 0;
      current = SharedEdge{vertical, at, lo, hi, below, above};
    }
    if (open) edges->push_back(current);
  }
}

bool Overlap(const CmRect& a, const CmRect& b) {
  return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

}  // namespace

std::vector<SharedEdge> ExtractSharedEdges(const FloorLayout& layout) {
  std::vector<SharedEdge> edges;
  ExtractFamily(layout, true, &edges);
  ExtractFamily(layout, false, &edges);
  return edges;
}

std::string CheckTiling(const FloorLayout& layout) {
  const CmRect& in = layout.interior;
  long long area = 0;
  for (size_t i = 0; i < layout.spaces.size(); ++i) {
    const CmRect& r = layout.spaces[i].rect;
    if (r.Width() <= 0 || r.Height() <= 0) return "space " + std::to_string(i) + " is empty";
    if (r.x0 < in.x0 || r.y0 < in.y0 || r.x1 > in.x1 || r.y1 > in.y1) {
      return "space " + std::to_string(i) + " " + r.ToString() + " leaves the interior " +
             in.ToString();
    }
    for (size_t j = 0; j < i; ++j) {
      if (Overlap(r, layout.spaces[j].rect)) {
        return "spaces " + std::to_string(j) + " and " + std::to_string(i) + " overlap";
      }
    }
    area += static_cast<long long>(r.Width()) * r.Height();
  }
  if (area != static_cast<long long>(in.Width()) * in.Height()) {
    return "spaces cover " + std::to_string(area) + " cm^2 of the interior's " +
           std::to_string(static_cast<long long>(in.Width()) * in.Height());
  }
  return "";
}

}  // namespace millimap
