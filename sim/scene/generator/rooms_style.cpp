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
  b.corridor_cm = DrawCm(rng, 100, 140, 10);
  b.ceiling_cm = DrawCm(rng, 250, 270, 10);
  b.p_window = rng.Uniform(0.5, 0.9);
  b.doors.p_solid = rng.Uniform(0.1, 0.5);
  b.doors.p_open = rng.Uniform(0.3, 0.8);
  b.doors.min_width_cm = 76;
  b.doors.max_width_cm = 86;
  b.doors.height_cm = DrawCm(rng, 200, 210, 5);
  b.windows.kind = OpeningKind::kWindow;
  const bool single = rng.Bernoulli(0.5);
  b.windows.construction = single ? "glass_6mm" : "double_glazing";
  b.windows.panel_thickness_m = single ? 0.006 : 0.024;
  b.windows.sill_cm = DrawCm(rng, 85, 100, 5);
  b.windows.height_cm = DrawCm(rng, 100, 130, 10);
  b.windows.min_width_cm = DrawCm(rng, 70, 100, 10);
  b.windows.max_width_cm = b.windows.min_width_cm + DrawCm(rng, 20, 60, 10);
  return b;
}

GeneratedFloor GenerateRoomsFloor(const RoomsBuilding& b, uint64_t seed, int level) {
  Random rng(seed, 1 + static_cast<uint64_t>(level));
  const CmRect& in = b.interior;
  const int c = b.corridor_cm;
  FloorLayout layout;
  layout.interior = in;

  // The spine, end wall to end wall, at a random depth.
  const int y0 = in.y0 + DrawCm(rng, kMinPlotCm, in.Height() - c - kMinPlotCm, 10);
  const int y1 = y0 + c;
  layout.Add(SpaceKind::kCorridor, {in.x0, y0, in.x1, y1});
  // Branches: none, one to a long wall (a T), or one to each (a cross).
  const int branches = rng.UniformInt(0, 2);
  const bool first_north = rng.Bernoulli(0.5);
  std::vector<Plot> plots;
  for (bool north : {true, false}) {
    const CmRect side = north ? CmRect{in.x0, y1, in.x1, in.y1} : CmRect{in.x0, in.y0, in.x1, y0};
    const bool branch = branches == 2 || (branches == 1 && north == first_north);
    if (!branch) {
      plots.push_back({side, north});
      continue;
    }
    const int xb = DrawCm(rng, in.x0 + kMinPlotCm, in.x1 - kMinPlotCm - c, 10);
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
  const auto rule = [&](int i, int j) -> std::optional<WallSpec> {
    const bool ci = layout.spaces[i].kind == SpaceKind::kCorridor;
    const bool cj = layout.spaces[j].kind == SpaceKind::kCorridor;
    if (ci && cj) return std::nullopt;
    const bool block = (ci || cj) ? block_corridor : block_partitions;
    return block ? WallSpec{"concrete_block_plaster", 15} : WallSpec{"stud_wall", 10};
  };
  PlanBuilder builder(layout, Metres(b.ceiling_cm));
  builder.AddOuterWall({"concrete_block_plaster", b.outer_wall_cm});
  builder.AddInteriorWalls(rule);
  PlaceRoomDoors(builder, b.doors, rng);
  for (int i = 0; i < static_cast<int>(layout.spaces.size()); ++i) {
    const bool room = layout.spaces[i].kind == SpaceKind::kRoom;
    if (rng.Bernoulli(room ? b.p_window : 0.3)) PlaceWindows(builder, i, b.windows, 1, false, rng);
  }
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

  GeneratedFloor floor;
  floor.plan = builder.plan();
  floor.plan.name = "rooms_s" + std::to_string(seed) + "_floor_" + std::to_string(level);
  floor.plan.level = level;
  floor.plan.ceiling_height = Metres(b.ceiling_cm);
  floor.layout = layout;
  return floor;
}

}  // namespace millimap
