#include "sim/scene/generator/plan_builder.h"

#include <algorithm>
#include <cmath>

namespace millimap {
namespace {

Eigen::Vector2d PointCm(int x, int y) { return {Metres(x), Metres(y)}; }

const char* OpeningPrefix(OpeningKind kind) { return ToString(kind); }

const char* ObjectPrefix(ObjectKind kind) {
  switch (kind) {
    case ObjectKind::kPillar:
      return "pillar";
    case ObjectKind::kHandrail:
      return "rail";
    case ObjectKind::kBox:
      break;
  }
  return "box";
}

}  // namespace

PlanBuilder::PlanBuilder(const FloorLayout& layout, double wall_height_m)
    : layout_(layout), edges_(ExtractSharedEdges(layout)), wall_height_m_(wall_height_m) {}

void PlanBuilder::AddOuterWall(const WallSpec& spec) {
  const CmRect& in = layout_.interior;
  Wall wall;
  wall.id = "outer";
  wall.polyline = {PointCm(in.x0, in.y0), PointCm(in.x1, in.y0), PointCm(in.x1, in.y1),
                   PointCm(in.x0, in.y1)};
  wall.closed = true;
  wall.thickness = Metres(spec.thickness_cm);
  wall.height = wall_height_m_;
  wall.construction = spec.construction;
  const int index = static_cast<int>(plan_.walls.size());
  plan_.walls.push_back(wall);
  // Polyline positions: south edge 0..W (x rising), east W..W+H (y rising), north
  // W+H..2W+H (x falling), west 2W+H..2W+2H (y falling).
  const int w = in.Width(), h = in.Height();
  for (const SharedEdge& edge : edges_) {
    if (edge.below >= 0 && edge.above >= 0) continue;
    WallSpan span{edge, index, 0, 1, {}};
    if (!edge.vertical && edge.at == in.y0) {
      span.origin_cm = edge.lo - in.x0;
    } else if (edge.vertical && edge.at == in.x1) {
      span.origin_cm = w + edge.lo - in.y0;
    } else if (!edge.vertical && edge.at == in.y1) {
      span.origin_cm = w + h + in.x1 - edge.lo;
      span.direction = -1;
    } else {
      span.origin_cm = 2 * w + h + in.y1 - edge.lo;
      span.direction = -1;
    }
    spans_.push_back(span);
  }
}

void PlanBuilder::AddInteriorWalls(const WallRule& rule) {
  for (const SharedEdge& edge : edges_) {
    if (edge.below < 0 || edge.above < 0) continue;
    const std::optional<WallSpec> spec = rule(edge.below, edge.above);
    if (!spec) continue;
    Wall wall;
    wall.id = "w" + std::to_string(plan_.walls.size());
    wall.polyline =
        edge.vertical
            ? std::vector<Eigen::Vector2d>{PointCm(edge.at, edge.lo), PointCm(edge.at, edge.hi)}
            : std::vector<Eigen::Vector2d>{PointCm(edge.lo, edge.at), PointCm(edge.hi, edge.at)};
    wall.thickness = Metres(spec->thickness_cm);
    wall.height = wall_height_m_;
    wall.construction = spec->construction;
    spans_.push_back(WallSpan{edge, static_cast<int>(plan_.walls.size()), 0, 1, {}});
    plan_.walls.push_back(wall);
  }
}

std::vector<int> PlanBuilder::SpansBetween(int a, int b) const {
  std::vector<int> found;
  for (int i = 0; i < static_cast<int>(spans_.size()); ++i) {
    const SharedEdge& e = spans_[i].edge;
    if ((e.below == a && e.above == b) || (e.below == b && e.above == a)) found.push_back(i);
  }
  std::stable_sort(found.begin(), found.end(),
                   [&](int i, int j) { return spans_[i].edge.Length() > spans_[j].edge.Length(); });
  return found;
}

bool PlanBuilder::PlaceOpening(int span_index, Opening opening, Random& rng, int end_margin_cm,
                               int gap_cm) {
  WallSpan& span = spans_[span_index];
  const int width = static_cast<int>(std::lround(opening.width * 100));
  // Free stretches of the span, then the ranges of centres that fit in each.
  std::vector<WallSpan::Used> used = span.used;
  std::sort(used.begin(), used.end(),
            [](const auto& a, const auto& b) { return a.lo_cm < b.lo_cm; });
  std::vector<std::pair<int, int>> centres;  // [first, last] centre, cm
  int cursor = end_margin_cm;
  const int end = span.edge.Length() - end_margin_cm;
  auto add_free = [&](int lo, int hi) {
    if (hi - lo >= width) centres.emplace_back(lo + width / 2, hi - (width - width / 2));
  };
  for (const auto& u : used) {
    add_free(cursor, std::min(u.lo_cm, end));
    cursor = std::max(cursor, u.hi_cm);
  }
  add_free(cursor, end);
  if (centres.empty()) return false;
  long long total = 0;
  for (const auto& [lo, hi] : centres) total += hi - lo + 1;
  long long pick = static_cast<long long>(rng.NextU64() % static_cast<uint64_t>(total));
  int centre = centres.front().first;
  for (const auto& [lo, hi] : centres) {
    if (pick <= hi - lo) {
      centre = lo + static_cast<int>(pick);
      break;
    }
    pick -= hi - lo + 1;
  }
  span.used.push_back({centre - width / 2 - gap_cm, centre + (width - width / 2) + gap_cm});
  opening.width = Metres(width);
  opening.wall = plan_.walls[span.wall].id;
  opening.position = Metres(span.origin_cm + span.direction * centre);
  int& counter = counters_[static_cast<int>(opening.kind)];
  opening.id = std::string(OpeningPrefix(opening.kind)) + std::to_string(counter++);
  placed_.push_back(PlacedOpening{span_index, centre, width, opening.kind});
  plan_.openings.push_back(opening);
  return true;
}

Eigen::Vector2d PlanBuilder::SpanPoint(int span_index, int along_cm, int across_cm) const {
  const SharedEdge& e = spans_[span_index].edge;
  return e.vertical ? PointCm(e.at + across_cm, e.lo + along_cm)
                    : PointCm(e.lo + along_cm, e.at + across_cm);
}

void PlanBuilder::AddObject(FloorObject object) {
  int& counter = counters_[4 + static_cast<int>(object.kind)];
  object.id = std::string(ObjectPrefix(object.kind)) + std::to_string(counter++);
  plan_.objects.push_back(std::move(object));
}

int PlanBuilder::MaxWallThicknessAround(int index) const {
  double thickest = 0;
  for (const WallSpan& span : spans_) {
    if (span.edge.below == index || span.edge.above == index) {
      thickest = std::max(thickest, plan_.walls[span.wall].thickness);
    }
  }
  return static_cast<int>(std::lround(thickest * 100));
}

}  // namespace millimap
