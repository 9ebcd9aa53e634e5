#include "sim/scene/generator/furniture.h"

#include <algorithm>
#include <cmath>

#include "sim/scene/generator/generator_draws.h"

namespace millimap {
namespace {

bool Overlap(const CmRect& a, const CmRect& b) {
  return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

CmRect Grow(const CmRect& r, int by) { return {r.x0 - by, r.y0 - by, r.x1 + by, r.y1 + by}; }

// Floor in front of and behind every door or lift door in the room's walls.
std::vector<CmRect> DoorZones(const PlanBuilder& builder, int room, int clearance_cm) {
  std::vector<CmRect> zones;
  for (const PlacedOpening& opening : builder.openings()) {
    if (opening.kind != OpeningKind::kDoor && opening.kind != OpeningKind::kLift) continue;
    const SharedEdge& e = builder.span(opening.span).edge;
    if (e.below != room && e.above != room) continue;
    const int lo = e.lo + opening.centre_cm - opening.width_cm / 2 - 30;
    const int hi = e.lo + opening.centre_cm + opening.width_cm / 2 + 30;
    zones.push_back(e.vertical ? CmRect{e.at - clearance_cm, lo, e.at + clearance_cm, hi}
                               : CmRect{lo, e.at - clearance_cm, hi, e.at + clearance_cm});
  }
  return zones;
}

// Bounding boxes of the objects already in the plan (pillars, handrails), in cm.
std::vector<CmRect> ObjectBounds(const FloorPlan& plan) {
  std::vector<CmRect> bounds;
  for (const FloorObject& object : plan.objects) {
    CmRect b{1 << 30, 1 << 30, -(1 << 30), -(1 << 30)};
    for (const Eigen::Vector2d& p : object.footprint) {
      b.x0 = std::min(b.x0, static_cast<int>(std::floor(p.x() * 100)));
      b.y0 = std::min(b.y0, static_cast<int>(std::floor(p.y() * 100)));
      b.x1 = std::max(b.x1, static_cast<int>(std::ceil(p.x() * 100)));
      b.y1 = std::max(b.y1, static_cast<int>(std::ceil(p.y() * 100)));
    }
    bounds.push_back(b);
  }
  return bounds;
}

FloorObject Box(const CmRect& r, int height_cm, const std::string& construction) {
  FloorObject box;
  box.kind = ObjectKind::kBox;
  box.footprint = {{Metres(r.x0), Metres(r.y0)},
                   {Metres(r.x1), Metres(r.y0)},
                   {Metres(r.x1), Metres(r.y1)},
                   {Metres(r.x0), Metres(r.y1)}};
  box.base = 0;
  box.height = Metres(height_cm);
  box.construction = construction;
  return box;
}

}  // namespace

FurnitureStyle OutOfSetFurniture(int min_items, int max_items) {
  FurnitureStyle style;
  style.min_items = min_items;
  style.max_items = max_items;
  style.kinds = {{120, 180, 70, 90, 72, 76, "wood_table"},
                 {42, 50, 42, 50, 80, 95, "wood_chair"},
                 {150, 210, 80, 95, 75, 90, "upholstered_sofa"},
                 {50, 60, 40, 48, 82, 88, "ceramic_basin"},
                 {55, 60, 60, 65, 85, 185, "fridge"}};
  return style;
}

void PlaceFurniture(PlanBuilder& builder, int room, const FurnitureStyle& style, Random& rng) {
  if (style.kinds.empty()) return;
  // The room's floor inside its walls, with 2 cm to spare.
  const int inset = (builder.MaxWallThicknessAround(room) + 1) / 2 + 2;
  const CmRect inner = Grow(builder.layout().spaces[room].rect, -inset);
  std::vector<CmRect> blocked = DoorZones(builder, room, style.door_clearance_cm);
  for (const CmRect& b : ObjectBounds(builder.plan())) {
    blocked.push_back(Grow(b, style.clearance_cm));
  }
  const int items = rng.UniformInt(style.min_items, style.max_items);
  for (int item = 0; item < items; ++item) {
    const FurnitureKind& kind =
        style.kinds[rng.UniformInt(0, static_cast<int>(style.kinds.size()) - 1)];
    const int length = DrawCm(rng, kind.min_length_cm, kind.max_length_cm, 2);
    const int depth = DrawCm(rng, kind.min_depth_cm, kind.max_depth_cm, 2);
    const int height = DrawCm(rng, kind.min_height_cm, kind.max_height_cm, 2);
    // Keep a walkable core: the box may take at most a third of the room's narrow side.
    if (3 * depth > std::min(inner.Width(), inner.Height())) continue;
    for (int attempt = 0; attempt < 12; ++attempt) {
      const int side = rng.UniformInt(0, 3);  // 0 south, 1 east, 2 north, 3 west wall
      const bool along_x = side % 2 == 0;
      const int span = along_x ? inner.Width() : inner.Height();
      if (length > span) continue;
      const int offset = DrawCm(rng, 0, span - length);
      CmRect r;
      if (along_x) {
        r.x0 = inner.x0 + offset;
        r.x1 = r.x0 + length;
        r.y0 = side == 0 ? inner.y0 : inner.y1 - depth;
        r.y1 = r.y0 + depth;
      } else {
        r.y0 = inner.y0 + offset;
        r.y1 = r.y0 + length;
        r.x0 = side == 3 ? inner.x0 : inner.x1 - depth;
        r.x1 = r.x0 + depth;
      }
      const bool clear = std::none_of(blocked.begin(), blocked.end(),
                                      [&](const CmRect& b) { return Overlap(r, b); });
      if (!clear) continue;
      builder.AddObject(Box(r, height, kind.construction));
      blocked.push_back(Grow(r, style.clearance_cm));
      break;
    }
  }
}

}  // namespace millimap
