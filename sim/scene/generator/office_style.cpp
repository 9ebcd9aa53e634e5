#include "sim/scene/generator/office_style.h"

#include <algorithm>
#include <cmath>

#include "sim/core/random.h"
#include "sim/scene/generator/furniture.h"
#include "sim/scene/generator/plan_builder.h"
#include "sim/scene/generator/room_openings.h"

namespace millimap {
namespace {

constexpr int kMinAtriumCm = 300;
constexpr int kRailInsetCm = 10;     // glass handrail line inside the atrium's edge
constexpr int kRailThicknessCm = 2;  // glass_handrail panel
constexpr int kRailHeightCm = 110;   // guard height
constexpr uint64_t kOutOfSetStream = 1000;  // + level: the out-of-set objects' draws

int CoreWidth(const OfficeBuilding& b) { return b.lifts * b.lift_width_cm + b.service_room_cm; }

FloorObject Prism(ObjectKind kind, const CmRect& r, int height_cm, const char* construction) {
  FloorObject object;
  object.kind = kind;
  object.footprint = {{Metres(r.x0), Metres(r.y0)},
                      {Metres(r.x1), Metres(r.y0)},
                      {Metres(r.x1), Metres(r.y1)},
                      {Metres(r.x0), Metres(r.y1)}};
  object.height = Metres(height_cm);
  object.construction = construction;
  return object;
}

// Concrete pillars at the atrium's corners (and mid-sides when long), glass handrails between.
void AddAtriumObjects(PlanBuilder& builder, const CmRect& a, const OfficeBuilding& b) {
  const int p = b.pillar_cm;
  std::vector<int> xs = {a.x0};  // pillar west sides along the south and north edges
  if (a.Width() > 900) xs.push_back((a.x0 + a.x1 - p) / 2);
  xs.push_back(a.x1 - p);
  for (int y : {a.y0, a.y1 - p}) {
    for (int x : xs) {
      builder.AddObject(
          Prism(ObjectKind::kPillar, {x, y, x + p, y + p}, b.ceiling_cm, "concrete_pillar"));
    }
  }
  for (int y : {a.y0 + kRailInsetCm, a.y1 - kRailInsetCm - kRailThicknessCm}) {
    for (size_t i = 0; i + 1 < xs.size(); ++i) {
      builder.AddObject(Prism(ObjectKind::kHandrail,
                              {xs[i] + p, y, xs[i + 1], y + kRailThicknessCm}, kRailHeightCm,
                              "glass_handrail"));
    }
  }
  for (int x : {a.x0 + kRailInsetCm, a.x1 - kRailInsetCm - kRailThicknessCm}) {
    builder.AddObject(Prism(ObjectKind::kHandrail, {x, a.y0 + p, x + kRailThicknessCm, a.y1 - p},
                            kRailHeightCm, "glass_handrail"));
  }
}

// Breakpoints along x of one office band: offices between min and max wide; where an end column
// closes the corridor, the corner office reaches 2.5 to 3.5 m past it so its door finds the
// corridor; some neighbours merge into meeting rooms.
std::vector<int> BandBreaks(const OfficeBuilding& b, int x_w, int x_e, int min_w, int max_w,
                            double p_merge, Random& rng) {
  const CmRect& in = b.interior;
  const int lo = b.west_column ? x_w + DrawCm(rng, 250, 350, 10) : in.x0;
  const int hi = b.east_column ? x_e - DrawCm(rng, 250, 350, 10) : in.x1;
  std::vector<int> breaks = PartitionLength(rng, lo, hi, min_w, max_w);
  breaks.front() = in.x0;
  breaks.back() = in.x1;
  std::vector<int> merged = {breaks.front()};
  for (size_t i = 1; i + 1 < breaks.size(); ++i) {
    if (!rng.Bernoulli(p_merge)) merged.push_back(breaks[i]);
  }
  merged.push_back(breaks.back());
  return merged;
}

enum class Front { kGlassWall, kStudWithPanes, kStud, kBlock };

}  // namespace

OfficeBuilding DrawOfficeBuilding(uint64_t seed) {
  Random rng(seed, 0);
  OfficeBuilding b;
  b.outer_wall_cm = DrawCm(rng, 25, 35, 5);
  b.corridor_cm = DrawCm(rng, 160, 240, 10);
  b.office_depth_cm = DrawCm(rng, 290, 380, 10);
  b.atrium_depth_cm = DrawCm(rng, 360, 520, 10);
  const int depth = 2 * b.office_depth_cm + 2 * b.corridor_cm + b.atrium_depth_cm;
  const double area_m2 = rng.Uniform(258, 292);  // gross, at the outer faces
  const int outer_depth = depth + b.outer_wall_cm;
  const int outer_width = static_cast<int>(std::lround(area_m2 * 1e4 / outer_depth));
  const int half = b.outer_wall_cm / 2;
  b.interior = {half, half, outer_width - (b.outer_wall_cm - half),
                outer_depth - (b.outer_wall_cm - half)};
  const int width = b.interior.Width();

  b.lifts = rng.UniformInt(2, 3);
  b.lift_width_cm = DrawCm(rng, 190, 230, 10);
  b.lift_door_cm = DrawCm(rng, 90, 110, 10);
  b.service_room_cm = rng.Bernoulli(0.6) ? DrawCm(rng, 240, 320, 10) : 0;
  // Shrink the core until the atrium keeps at least kMinAtriumCm between three corridor widths.
  while (3 * b.corridor_cm + CoreWidth(b) + kMinAtriumCm > width) {
    if (b.service_room_cm > 0) {
      b.service_room_cm = 0;
    } else if (b.lifts > 2) {
      --b.lifts;
    } else if (b.lift_width_cm > 180) {
      b.lift_width_cm -= 10;
    } else {
      b.corridor_cm -= 10;  // keep the depth: give the atrium what the corridors lose
      b.atrium_depth_cm += 20;
    }
  }
  b.lift_door_cm = std::min(b.lift_door_cm, b.lift_width_cm - 70);
  b.end_column_cm = DrawCm(rng, 300, 380, 10);
  const int spare = width - 3 * b.corridor_cm - CoreWidth(b) - 450;
  const int columns = rng.UniformInt(0, std::clamp(spare / b.end_column_cm, 0, 2));
  const bool west_first = rng.Bernoulli(0.5);
  b.west_column = columns == 2 || (columns == 1 && west_first);
  b.east_column = columns == 2 || (columns == 1 && !west_first);
  if (columns == 0) b.end_column_cm = 0;
  b.atrium_width_cm = width - columns * b.end_column_cm - 3 * b.corridor_cm - CoreWidth(b);
  b.core_east = rng.Bernoulli(0.5);
  b.lifts_face_north = rng.Bernoulli(0.5);
  b.service_room_outer = rng.Bernoulli(0.5);
  b.pillar_cm = DrawCm(rng, 40, 60, 10);
  b.ceiling_cm = DrawCm(rng, 280, 320, 10);
  b.p_glass_front = rng.Uniform(0.3, 0.9);

  b.doors.p_solid = rng.Uniform(0.3, 0.9);
  b.doors.p_open = rng.Uniform(0.15, 0.6);
  b.doors.min_width_cm = 90;
  b.doors.max_width_cm = 100;
  b.panes.kind = OpeningKind::kGlass;
  const bool full_height = rng.Bernoulli(0.5);
  b.panes.sill_cm = full_height ? 0 : DrawCm(rng, 80, 100, 10);
  b.panes.height_cm = full_height ? DrawCm(rng, 210, 240, 10) : DrawCm(rng, 110, 140, 10);
  b.panes.min_width_cm = DrawCm(rng, 80, 120, 10);
  b.panes.max_width_cm = b.panes.min_width_cm + DrawCm(rng, 40, 120, 10);
  b.windows.kind = OpeningKind::kWindow;
  b.windows.construction = "double_glazing";
  b.windows.panel_thickness_m = 0.024;
  b.windows.sill_cm = DrawCm(rng, 80, 100, 10);
  b.windows.height_cm = DrawCm(rng, 130, 170, 10);
  b.windows.min_width_cm = DrawCm(rng, 100, 150, 10);
  b.windows.max_width_cm = b.windows.min_width_cm + DrawCm(rng, 20, 80, 10);
  // Drawn last, so the layout draws above stay those of earlier versions.
  b.doors.p_fire = (1 - b.doors.p_solid) * rng.Uniform(0.3, 0.7);  // fire_door_fd60
  return b;
}

GeneratedFloor GenerateOfficeFloor(const OfficeBuilding& b, uint64_t seed, int level) {
  Random rng(seed, 1 + static_cast<uint64_t>(level));
  const CmRect& in = b.interior;
  const int c = b.corridor_cm;
  const int ys0 = in.y0 + b.office_depth_cm, ys1 = ys0 + c;
  const int yn0 = ys1 + b.atrium_depth_cm, yn1 = yn0 + c;
  const int x_w = in.x0 + (b.west_column ? b.end_column_cm : 0);
  const int x_e = in.x1 - (b.east_column ? b.end_column_cm : 0);

  FloorLayout layout;
  layout.interior = in;
  const int south = layout.Add(SpaceKind::kCorridor, {x_w, ys0, x_e, ys1});
  const int north = layout.Add(SpaceKind::kCorridor, {x_w, yn0, x_e, yn1});
  const int facing = b.lifts_face_north ? north : south;
  std::vector<bool> core;  // per space: part of the concrete core
  // The middle row, west to east: link, atrium, gap, core, link (mirrored when the core is west).
  enum class Piece { kLink, kAtrium, kCore };
  std::vector<std::pair<Piece, int>> row = {{Piece::kLink, c},
                                            {Piece::kAtrium, b.atrium_width_cm},
                                            {Piece::kLink, c},
                                            {Piece::kCore, CoreWidth(b)},
                                            {Piece::kLink, c}};
  if (!b.core_east) std::reverse(row.begin(), row.end());
  int x = x_w;
  CmRect atrium;
  for (const auto& [piece, width] : row) {
    const CmRect r{x, ys1, x + width, yn0};
    x += width;
    if (piece == Piece::kLink) {
      layout.Add(SpaceKind::kCorridor, r);
    } else if (piece == Piece::kAtrium) {
      atrium = r;
      layout.Add(SpaceKind::kAtrium, r);
    } else {
      // Lift shafts and the service room, listed from the atrium side outwards.
      std::vector<std::pair<bool, int>> parts(b.lifts, {false, b.lift_width_cm});
      if (b.service_room_cm > 0) {
        parts.insert(b.service_room_outer ? parts.end() : parts.begin(), {true, b.service_room_cm});
      }
      if (!b.core_east) std::reverse(parts.begin(), parts.end());
      int px = r.x0;
      for (const auto& [service, w] : parts) {
        layout.Add(service ? SpaceKind::kRoom : SpaceKind::kLift, {px, ys1, px + w, yn0},
                   service ? facing : -1);
        core.resize(layout.spaces.size(), false);
        core.back() = true;
        px += w;
      }
    }
  }
  // End columns: one or two offices each, doors onto the link corridor.
  for (bool west : {true, false}) {
    if (!(west ? b.west_column : b.east_column)) continue;
    const std::vector<int> ys = PartitionLength(rng, ys0, yn1, 300, 520);
    for (size_t i = 0; i + 1 < ys.size(); ++i) {
      const CmRect r =
          west ? CmRect{in.x0, ys[i], x_w, ys[i + 1]} : CmRect{x_e, ys[i], in.x1, ys[i + 1]};
      layout.Add(SpaceKind::kRoom, r);
    }
  }
  // Office bands along the south and north walls.
  const int min_w = DrawCm(rng, 260, 300, 10);
  const int max_w = min_w + DrawCm(rng, 80, 180, 10);
  const double p_merge = rng.Uniform(0.0, 0.25);
  for (bool is_south : {true, false}) {
    const std::vector<int> xs = BandBreaks(b, x_w, x_e, min_w, max_w, p_merge, rng);
    for (size_t i = 0; i + 1 < xs.size(); ++i) {
      const CmRect r =
          is_south ? CmRect{xs[i], in.y0, xs[i + 1], ys0} : CmRect{xs[i], yn1, xs[i + 1], in.y1};
      layout.Add(SpaceKind::kRoom, r, is_south ? south : north);
    }
  }
  core.resize(layout.spaces.size(), false);

  // Per room: how its corridor front is built; per floor: stud or block partitions.
  std::vector<Front> front(layout.spaces.size(), Front::kStud);
  for (size_t i = 0; i < layout.spaces.size(); ++i) {
    if (rng.Bernoulli(b.p_glass_front)) {
      front[i] = rng.Bernoulli(0.5) ? Front::kGlassWall : Front::kStudWithPanes;
    } else {
      front[i] = rng.Bernoulli(0.3) ? Front::kBlock : Front::kStud;
    }
  }
  const bool block_partitions = rng.Bernoulli(0.3);
  const auto rule = [&](int i, int j) -> std::optional<WallSpec> {
    const SpaceKind a = layout.spaces[i].kind, k = layout.spaces[j].kind;
    const auto open = [](SpaceKind s) {
      return s == SpaceKind::kCorridor || s == SpaceKind::kAtrium;
    };
    if (open(a) && open(k)) return std::nullopt;
    if (core[i] || core[j]) return WallSpec{"concrete_wall", 20};
    if (a == SpaceKind::kRoom && k == SpaceKind::kRoom) {
      return block_partitions ? WallSpec{"concrete_block_plaster", 15} : WallSpec{"stud_wall", 10};
    }
    switch (front[a == SpaceKind::kRoom ? i : j]) {
      case Front::kGlassWall:
        return WallSpec{"glass_6mm", 5};
      case Front::kBlock:
        return WallSpec{"concrete_block_plaster", 15};
      default:
        return WallSpec{"stud_wall", 10};
    }
  };

  PlanBuilder builder(layout, Metres(b.ceiling_cm));
  builder.AddOuterWall({"concrete_wall", b.outer_wall_cm});
  builder.AddInteriorWalls(rule);
  for (int i = 0; i < static_cast<int>(layout.spaces.size()); ++i) {
    if (layout.spaces[i].kind != SpaceKind::kLift) continue;
    const std::vector<int> spans = builder.SpansBetween(i, facing);
    if (!spans.empty()) builder.PlaceOpening(spans.front(), MakeLiftDoor(b.lift_door_cm), rng);
  }
  PlaceRoomDoors(builder, b.doors, rng);
  for (int i = 0; i < static_cast<int>(layout.spaces.size()); ++i) {
    const Space& s = layout.spaces[i];
    if (s.kind == SpaceKind::kAtrium || s.kind == SpaceKind::kLift) continue;
    if (s.kind == SpaceKind::kRoom && front[i] == Front::kStudWithPanes && s.door_to >= 0) {
      for (int span : builder.SpansBetween(i, s.door_to)) {
        const int panes = rng.UniformInt(1, 3);
        for (int k = 0; k < panes; ++k) builder.PlaceOpening(span, DrawGlazing(rng, b.panes), rng);
      }
    }
    PlaceWindows(builder, i, b.windows, s.kind == SpaceKind::kRoom ? 2 : 1,
                 s.kind == SpaceKind::kRoom, rng);
  }
  AddAtriumObjects(builder, atrium, b);
  FurnitureStyle furniture;
  furniture.min_items = 1;
  furniture.max_items = 3;
  furniture.kinds = {{120, 160, 60, 80, 72, 76, "chipboard_furniture"},    // desk
                     {80, 100, 40, 50, 100, 200, "metal_cabinet"},         // filing cabinet
                     {80, 120, 30, 40, 180, 200, "chipboard_furniture"}};  // bookcase
  for (int i = 0; i < static_cast<int>(layout.spaces.size()); ++i) {
    if (layout.spaces[i].kind == SpaceKind::kRoom && !core[i])
      PlaceFurniture(builder, i, furniture, rng);
  }
  // Out-of-set objects (meeting tables, chairs, sofas, basins, fridges) from their own stream.
  Random extra(seed, kOutOfSetStream + static_cast<uint64_t>(level));
  for (int i = 0; i < static_cast<int>(layout.spaces.size()); ++i) {
    if (layout.spaces[i].kind == SpaceKind::kRoom && !core[i])
      PlaceFurniture(builder, i, OutOfSetFurniture(0, 2), extra);
  }

  GeneratedFloor floor;
  floor.plan = builder.plan();
  floor.plan.name = "office_s" + std::to_string(seed) + "_floor_" + std::to_string(level);
  floor.plan.level = level;
  floor.plan.ceiling_height = Metres(b.ceiling_cm);
  floor.layout = layout;
  return floor;
}

}  // namespace millimap
