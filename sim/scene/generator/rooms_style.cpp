#include "sim/scene/generator/rooms_style.h"

#include <cmath>

#include "sim/core/random.h"
#include "sim/scene/generator/furniture.h"
#include "sim/scene/generator/plan_builder.h"
#include "sim/scene/generator/room_openings.h"

namespace millimap {
namespace {

constexpr int kMinRoomCm = 240;  // narrowest room side
constexpr int kMinPlotCm = 260;  // narrowest plot between corridors and walls
constexpr uint64_t kAdditionsStream = 1000;  // + level: lift door, glazing, out-of-set objects

// A plot beside the spine: rooms fill it in strips across, each strip a chain of rooms from
// the spine outwards.
struct Plot {
  CmRect rect;
  bool spine_below = false;  // the spine runs along the plot's low (south) edge
};

struct FloorDraws {
  int min_width_cm, max_width_cm;  // of a strip, along the spine
  int max_depth_cm;                // of one room, across the spine
  double p_extra_split;            // chance that a plot deep enough for two rooms gets two
};

void FillPlot(const Plot& plot, const FloorDraws& draws, Random& rng, FloorLayout* layout) {
  const CmRect& p = plot.rect;
  const std::vector<int> xs =
      PartitionLength(rng, p.x0, p.x1, draws.min_width_cm, draws.max_width_cm);
  for (size_t i = 0; i + 1 < xs.size(); ++i) {
    int max_depth = draws.max_depth_cm;
    if (p.Height() >= 2 * kMinRoomCm && rng.Bernoulli(draws.p_extra_split)) {
      max_depth = std::min(max_depth, p.Height() - kMinRoomCm);
    }
    std::vector<int> ys = PartitionLength(rng, p.y0, p.y1, kMinRoomCm, max_depth);
    // Chain from the spine outwards: the first room opens on a corridor, each next one on the
    // room before it.
    int previous = -1;
    for (size_t k = 0; k + 1 < ys.size(); ++k) {
      const size_t j = plot.spine_below ? k : ys.size() - 2 - k;
      previous = layout->Add(SpaceKind::kRoom, {xs[i], ys[j], xs[i + 1], ys[j + 1]}, previous);
    }
  }
}

// A sidelight in a wall the room shares with a corridor; false when none fits.
bool PlaceSidelight(PlanBuilder& builder, int room, const GlazingStyle& style, Random& rng) {
  const FloorLayout& layout = builder.layout();
  for (int other = 0; other < static_cast<int>(layout.spaces.size()); ++other) {
    if (layout.spaces[other].kind != SpaceKind::kCorridor) continue;
    for (int span : builder.SpansBetween(room, other)) {
      if (builder.PlaceOpening(span, DrawGlazing(rng, style), rng)) return true;
    }
  }
  return false;
}

// Sidelights beside the doors of rooms off a corridor (those have no door_to: their door went
// into a corridor wall), each with p_sidelight, and at least one a floor, so that every floor
// has glass a survey of its corridor reaches.
void PlaceSidelights(PlanBuilder& builder, const RoomsBuilding& b, Random& rng) {
  const FloorLayout& layout = builder.layout();
  std::vector<int> rooms;
  for (int i = 0; i < static_cast<int>(layout.spaces.size()); ++i) {
    if (layout.spaces[i].kind == SpaceKind::kRoom && layout.spaces[i].door_to < 0) {
      rooms.push_back(i);
    }
  }
  int placed = 0;
  for (int room : rooms) {
    if (rng.Bernoulli(b.p_sidelight)) placed += PlaceSidelight(builder, room, b.sidelights, rng);
  }
  for (size_t k = 0; placed == 0 && k < rooms.size(); ++k) {
    placed += PlaceSidelight(builder, rooms[k], b.sidelights, rng);
  }
}

}  // namespace

RoomsBuilding DrawRoomsBuilding(uint64_t seed) {
  Random rng(seed, 0);
  RoomsBuilding b;
  b.outer_wall_cm = DrawCm(rng, 20, 30, 5);
  const int outer_width = DrawCm(rng, 1350, 1700, 10);
  const double area_m2 = rng.Uniform(188, 212);  // gross, at the outer faces
  const int outer_depth = static_cast<int>(std::lround(area_m2 * 1e4 / outer_width));
  const int half = b.outer_wall_cm / 2;
  b.interior = {half, half, outer_width - (b.outer_wall_cm - half),
                outer_depth - (b.outer_wall_cm - half)};
  // Centre lines 140-170 cm apart: at least 1200 mm unobstructed between 13-17 cm walls (UK
  // Approved Document M vol. 2, 2015, para 3.14), which a robot keeping 0.35 m clearance drives.
  b.corridor_cm = DrawCm(rng, 140, 170, 10);
  b.ceiling_cm = DrawCm(rng, 250, 270, 10);
  b.p_window = rng.Uniform(0.5, 0.9);
  b.doors.p_solid = rng.Uniform(0.1, 0.5);
  b.doors.p_open = rng.Uniform(0.3, 0.8);
  // Effective clear widths of 825 mm or more, as doors at right angles to a corridor of at
  // least 1200 mm need (UK Approved Document M vol. 2, 2015, Table 2, new buildings), in whole
  // even cm: an open door is an empty hole of this width. The robot's route (0.25 m clearance on
  // a 0.1 m grid over the 5 cm map) passes 0.80 m holes wherever they lie on the grid, and only
  // some 0.76-0.78 m ones.
  b.doors.min_width_cm = 84;
  b.doors.max_width_cm = 94;
  b.doors.height_cm = DrawCm(rng, 200, 210, 5);
  b.windows.kind = OpeningKind::kWindow;
  const bool single = rng.Bernoulli(0.5);
  b.windows.construction = single ? "glass_4mm" : "double_glazing_4_16_4";
  b.windows.panel_thickness_m = single ? 0.004 : 0.024;
  b.windows.sill_cm = DrawCm(rng, 85, 100, 5);
  b.windows.height_cm = DrawCm(rng, 100, 130, 10);
  b.windows.min_width_cm = DrawCm(rng, 70, 100, 10);
  b.windows.max_width_cm = b.windows.min_width_cm + DrawCm(rng, 20, 60, 10);
  // Drawn last, so the draws above stay those of earlier versions.
  b.doors.p_fire = (1 - b.doors.p_solid) * rng.Uniform(0.1, 0.4);
  b.doors.hollow = "hollow_panel_door";
  b.doors.solid = "solid_pine_door";
  b.doors.fire = "fire_door_fd30";
  b.french_windows.kind = OpeningKind::kWindow;
  b.french_windows.construction = "double_glazing_4_16_4";
  b.french_windows.panel_thickness_m = 0.024;
  b.french_windows.sill_cm = 0;
  b.french_windows.height_cm = DrawCm(rng, 200, 210, 5);
  b.french_windows.min_width_cm = DrawCm(rng, 100, 140, 10);
  b.french_windows.max_width_cm = b.french_windows.min_width_cm + DrawCm(rng, 20, 60, 10);
  b.p_french = rng.Uniform(0.2, 0.5);
  b.sidelights.kind = OpeningKind::kGlass;
  b.sidelights.construction = "glass_4mm";
  b.sidelights.panel_thickness_m = 0.004;
  b.sidelights.sill_cm = DrawCm(rng, 5, 15, 5);
  b.sidelights.height_cm = 190;
  b.sidelights.min_width_cm = DrawCm(rng, 40, 50, 10);
  b.sidelights.max_width_cm = b.sidelights.min_width_cm + DrawCm(rng, 0, 20, 10);
  b.p_sidelight = rng.Uniform(0.2, 0.5);
  b.lift_width_cm = DrawCm(rng, 170, 210, 10);
  b.lift_door_cm = DrawCm(rng, 80, 90, 10);
  b.lift_north = rng.Bernoulli(0.5);
  return b;
}

GeneratedFloor GenerateRoomsFloor(const RoomsBuilding& b, uint64_t seed, int level) {
  Random rng(seed, 1 + static_cast<uint64_t>(level));
  const CmRect& in = b.interior;
  const int c = b.corridor_cm;
  FloorLayout layout;
  layout.interior = in;

  // The spine, end wall to end wall, at a random depth; the lift shaft at its west end fills
  // the depth of the plot on its side, so that plot starts past it.
  const int y0 = in.y0 + DrawCm(rng, kMinPlotCm, in.Height() - c - kMinPlotCm, 10);
  const int y1 = y0 + c;
  const int spine = layout.Add(SpaceKind::kCorridor, {in.x0, y0, in.x1, y1});
  const int lift_x1 = in.x0 + b.lift_width_cm;
  const int lift = layout.Add(SpaceKind::kLift, b.lift_north ? CmRect{in.x0, y1, lift_x1, in.y1}
                                                             : CmRect{in.x0, in.y0, lift_x1, y0});
  // Branches: none, one to a long wall (a T), or one to each (a cross).
  const int branches = rng.UniformInt(0, 2);
  const bool first_north = rng.Bernoulli(0.5);
  std::vector<Plot> plots;
  for (bool north : {true, false}) {
    CmRect side = north ? CmRect{in.x0, y1, in.x1, in.y1} : CmRect{in.x0, in.y0, in.x1, y0};
    if (north == b.lift_north) side.x0 = lift_x1;
    const bool branch = branches == 2 || (branches == 1 && north == first_north);
    if (!branch) {
      plots.push_back({side, north});
      continue;
    }
    const int xb = DrawCm(rng, side.x0 + kMinPlotCm, in.x1 - kMinPlotCm - c, 10);
    layout.Add(SpaceKind::kCorridor, {xb, side.y0, xb + c, side.y1});
    plots.push_back({{side.x0, side.y0, xb, side.y1}, north});
    plots.push_back({{xb + c, side.y0, side.x1, side.y1}, north});
  }
  FloorDraws draws;
  draws.min_width_cm = DrawCm(rng, kMinRoomCm, 280, 10);
  draws.max_width_cm = draws.min_width_cm + DrawCm(rng, 100, 200, 10);
  draws.max_depth_cm = DrawCm(rng, 420, 560, 10);
  draws.p_extra_split = rng.Uniform(0.1, 0.5);
  for (const Plot& plot : plots) FillPlot(plot, draws, rng, &layout);

  const bool block_corridor = rng.Bernoulli(0.5);
  const bool block_partitions = rng.Bernoulli(0.15);
  const WallSpec block{"block_wall_wet_plaster", 17}, stud{"timber_stud_wall", 13};
  const auto rule = [&](int i, int j) -> std::optional<WallSpec> {
    const SpaceKind ki = layout.spaces[i].kind, kj = layout.spaces[j].kind;
    const bool ci = ki == SpaceKind::kCorridor, cj = kj == SpaceKind::kCorridor;
    if (ci && cj) return std::nullopt;
    if (ki == SpaceKind::kLift || kj == SpaceKind::kLift) return block;  // the shaft
    return ((ci || cj) ? block_corridor : block_partitions) ? block : stud;
  };
  PlanBuilder builder(layout, Metres(b.ceiling_cm));
  builder.AddOuterWall({"cavity_block_wall", b.outer_wall_cm});
  builder.AddInteriorWalls(rule);
  PlaceRoomDoors(builder, b.doors, rng);
  Random extra(seed, kAdditionsStream + static_cast<uint64_t>(level));
  const std::vector<int> lift_spans = builder.SpansBetween(lift, spine);
  if (!lift_spans.empty()) {
    builder.PlaceOpening(lift_spans.front(),
                         MakeLiftDoor(b.lift_door_cm, "painted_steel_lift_door"), extra, 20);
  }
  for (int i = 0; i < static_cast<int>(layout.spaces.size()); ++i) {
    const Space& space = layout.spaces[i];
    const bool room = space.kind == SpaceKind::kRoom;
    if (space.kind == SpaceKind::kLift) continue;
    const bool french = room && extra.Bernoulli(b.p_french);
    if (rng.Bernoulli(room ? b.p_window : 0.3)) {
      PlaceWindows(builder, i, french ? b.french_windows : b.windows, 1, false, rng);
    }
  }
  PlaceSidelights(builder, b, extra);
  FurnitureStyle furniture;
  furniture.min_items = 2;
  furniture.max_items = 5;
  furniture.kinds = {{100, 140, 50, 70, 72, 76, "chipboard_furniture"},   // table or desk
                     {60, 100, 30, 40, 150, 200, "chipboard_furniture"},  // shelf
                     {50, 90, 45, 60, 100, 190, "metal_cabinet"},         // cabinet
                     {40, 70, 40, 70, 40, 80, "chipboard_furniture"}};    // crate
  for (int i = 0; i < static_cast<int>(layout.spaces.size()); ++i) {
    if (layout.spaces[i].kind == SpaceKind::kRoom) PlaceFurniture(builder, i, furniture, rng);
  }
  for (int i = 0; i < static_cast<int>(layout.spaces.size()); ++i) {
    if (layout.spaces[i].kind == SpaceKind::kRoom) {
      PlaceFurniture(builder, i, OutOfSetFurniture(0, 2), extra);
    }
  }

  GeneratedFloor floor;
  floor.plan = builder.plan();
  floor.plan.name = "rooms_s" + std::to_string(seed) + "_floor_" + std::to_string(level);
  floor.plan.level = level;
  floor.plan.ceiling_height = Metres(b.ceiling_cm);
  floor.layout = layout;
  return floor;
}

}  // namespace millimap
