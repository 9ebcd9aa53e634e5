// The robot reaches every room of every generated floor (seeds 1 to 20 of each style, all four
// floors) through its doors, as the coverage route plans it (sim/trajectory/coverage_route.h: the
// floor rasterised at 5 cm, the default clearance and planning grid, the route's own start in the
// largest free region). Every door and lift door is opened first: a closed door is a leaf for the
// sensors that the generator counts as passable, so what is checked is that each doorway is wide
// and clear enough for the robot, not which doors a floor happens to leave open.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "sim/scene/generator/building_generator.h"
#include "sim/scene/mesh/extrude.h"
#include "sim/scene/truth/ground_truth.h"
#include "sim/trajectory/coverage_route.h"
#include "tools/config/construction_config.h"

namespace millimap {
namespace {

// "" when the robot's route reaches every room and corridor of the floor, else those it does
// not; `reached_share` gets the share of the planning cells it fits in (traversable) inside the
// rooms and corridors that the route reaches.
std::string CheckRobotReach(const GeneratedFloor& floor, const ConstructionLibrary& library,
                            double* reached_share) {
  FloorPlan passable = floor.plan;
  for (Opening& o : passable.openings) {
    if (o.kind == OpeningKind::kDoor || o.kind == OpeningKind::kLift) o.open = true;
  }
  const RosMap map =
      RasteriseGroundTruth(ExtrudeFloorPlan(passable, library), GroundTruthOptions{}).occupancy;
  const ClearanceMap clearance(map);
  const GridPlanner planner(clearance, CoverageOptions{}.planner);
  std::vector<char> reached(planner.num_cells(), 0);
  for (int cell : planner.Reachable(ChooseStartCell(planner, std::nullopt))) reached[cell] = 1;

  std::string missing;
  int fits_total = 0, reached_total = 0;
  const std::vector<Space>& spaces = floor.layout.spaces;
  for (size_t i = 0; i < spaces.size(); ++i) {
    const Space& s = spaces[i];
    if (s.kind != SpaceKind::kRoom && s.kind != SpaceKind::kCorridor) continue;
    int fits = 0, in_reach = 0;
    for (int cell = 0; cell < planner.num_cells(); ++cell) {
      const Eigen::Vector2d p = planner.Centre(cell);
      if (!planner.Traversable(cell) || p.x() < Metres(s.rect.x0) || p.x() > Metres(s.rect.x1) ||
          p.y() < Metres(s.rect.y0) || p.y() > Metres(s.rect.y1)) {
        continue;
      }
      ++fits;
      in_reach += reached[cell];
    }
    fits_total += fits;
    reached_total += in_reach;
    if (in_reach == 0) {
      missing += "\n  " + std::string(ToString(s.kind)) + " " + std::to_string(i) + " " +
                 s.rect.ToString() + ": none of its " + std::to_string(fits) +
                 " cells the robot fits in is reached";
    }
  }
  *reached_share = fits_total > 0 ? double(reached_total) / fits_total : 0;
  return missing.empty() ? "" : floor.plan.name + ":" + missing;
}

TEST(GeneratedFloorRobotReach, EveryRoomReachableThroughDoorsTheRobotPasses) {
  const ConstructionLibrary library = config::LoadBundledConstructionLibrary();
  for (BuildingStyle style : {BuildingStyle::kOffice, BuildingStyle::kRooms}) {
    double least_share = 1;
    for (uint64_t seed = 1; seed <= 20; ++seed) {
      GeneratorOptions options;
      options.style = style;
      options.seed = seed;
      for (const GeneratedFloor& floor : GenerateBuildingFloors(options)) {
        double share = 0;
        EXPECT_EQ(CheckRobotReach(floor, library, &share), "");
        // And nearly all of the space it fits in: the rest are pockets behind furniture.
        EXPECT_GE(share, 0.95) << floor.plan.name;
        least_share = std::min(least_share, share);
      }
    }
    std::printf(
        "%s: the robot reaches at least %.1f %% of the rooms' and corridors' free space "
        "it fits in\n",
        ToString(style), 100 * least_share);
  }
}

}  // namespace
}  // namespace millimap
