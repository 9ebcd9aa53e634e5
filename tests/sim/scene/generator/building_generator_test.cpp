#include "sim/scene/generator/building_generator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <set>
#include <string>

#include "sim/core/error.h"
#include "sim/scene/generator/shared_edges.h"
#include "sim/scene/io/floor_plan_io.h"
#include "tests/sim/scene/generator/reachability.h"
#include "tools/config/construction_config.h"

namespace millimap {
namespace {

GeneratorOptions Options(BuildingStyle style, uint64_t seed, int floors = 4) {
  GeneratorOptions options;
  options.style = style;
  options.seed = seed;
  options.floors = floors;
  return options;
}

std::string BuildingYaml(const GeneratorOptions& options) {
  std::string text;
  for (const FloorPlan& plan : GenerateBuilding(options)) text += FloorPlanToYaml(plan);
  return text;
}

// Gross floor area at the outer wall's outer faces, m^2.
double GrossAreaM2(const FloorPlan& plan) {
  const Wall& outer = plan.walls.front();
  double lx = 1e9, ly = 1e9, hx = -1e9, hy = -1e9;
  for (const Eigen::Vector2d& v : outer.polyline) {
    lx = std::min(lx, v.x()), ly = std::min(ly, v.y()), hx = std::max(hx, v.x()),
    hy = std::max(hy, v.y());
  }
  return (hx - lx + outer.thickness) * (hy - ly + outer.thickness);
}

// Every check of one floor; "" when it passes: the layout tiles the interior, the plan passes
// ValidateFloorPlan, and on its ground-truth map (doors and lift doors, open or closed, counted
// as passable) a flood from the first room reaches every free cell of every room, corridor and
// lift but not the fenced atrium; the outside is not free.
std::string CheckFloor(const GeneratedFloor& floor, const ConstructionLibrary& library) {
  const FloorLayout& layout = floor.layout;
  const std::string tiling = CheckTiling(layout);
  if (!tiling.empty()) return floor.plan.name + ": " + tiling;
  try {
    ValidateFloorPlan(floor.plan, library, floor.plan.name);
  } catch (const InputError& e) {
    return e.what();
  }
  testing::Reachability reach(floor.plan, library);
  const auto first_room = std::find_if(layout.spaces.begin(), layout.spaces.end(),
                                       [](const Space& s) { return s.kind == SpaceKind::kRoom; });
  if (first_room == layout.spaces.end()) return floor.plan.name + ": no room";
  const CmRect& start = first_room->rect;
  if (!reach.FloodFrom({Metres(start.x0 + start.x1) / 2, Metres(start.y0 + start.y1) / 2})) {
    return floor.plan.name + ": the first room's centre is not free";
  }
  for (size_t i = 0; i < layout.spaces.size(); ++i) {
    const Space& s = layout.spaces[i];
    const std::string where = floor.plan.name + ": " + ToString(s.kind) + " " + std::to_string(i) +
                              " " + s.rect.ToString();
    const Eigen::Vector2d centre(Metres(s.rect.x0 + s.rect.x1) / 2,
                                 Metres(s.rect.y0 + s.rect.y1) / 2);
    if (s.kind == SpaceKind::kAtrium) {
      if (reach.Reached(centre)) return where + ": reached past the handrails";
      continue;
    }
    int free_cells = 0;
    const int unreached = reach.UnreachedFreeCells(s.rect, 0.2, &free_cells);
    if (unreached > 0) return where + ": " + std::to_string(unreached) + " free cells not reached";
    // Walls and furniture never fill more than half of a space.
    const int cells = static_cast<int>((s.rect.Width() - 40) * (s.rect.Height() - 40) / 25);
    if (2 * free_cells < cells) {
      return where + ": only " + std::to_string(free_cells) + " free cells";
    }
  }
  if (reach.Free({Metres(layout.interior.x0) - 0.5, Metres(layout.interior.y0) - 0.5})) {
    return floor.plan.name + ": the outside is free";
  }
  return "";
}

TEST(BuildingGenerator, SameSeedGivesTheSameBytes) {
  for (BuildingStyle style : {BuildingStyle::kOffice, BuildingStyle::kRooms}) {
    const std::string a = BuildingYaml(Options(style, 7));
    EXPECT_EQ(a, BuildingYaml(Options(style, 7)));
    EXPECT_NE(a, BuildingYaml(Options(style, 8)));
  }
}

TEST(BuildingGenerator, FloorsShareTheFootprintButNotTheInterior) {
  for (BuildingStyle style : {BuildingStyle::kOffice, BuildingStyle::kRooms}) {
    const std::vector<FloorPlan> plans = GenerateBuilding(Options(style, 3));
    ASSERT_EQ(plans.size(), 4u);
    for (size_t level = 1; level < plans.size(); ++level) {
      EXPECT_EQ(plans[level].level, static_cast<int>(level));
      EXPECT_EQ(plans[level].walls.front().polyline, plans[0].walls.front().polyline);
      EXPECT_NE(FloorPlanToYaml(plans[level]).substr(200), FloorPlanToYaml(plans[0]).substr(200));
    }
  }
}

TEST(BuildingGenerator, StyleNamesRoundTrip) {
  for (BuildingStyle style : {BuildingStyle::kOffice, BuildingStyle::kRooms}) {
    BuildingStyle parsed =
        style == BuildingStyle::kOffice ? BuildingStyle::kRooms : BuildingStyle::kOffice;
    EXPECT_TRUE(ParseBuildingStyle(ToString(style), &parsed));
    EXPECT_EQ(parsed, style);
  }
  BuildingStyle parsed;
  EXPECT_FALSE(ParseBuildingStyle("castle", &parsed));
}

TEST(BuildingGenerator, RejectsBadOptions) {
  GeneratorOptions options;
  options.floors = 0;
  std::string error;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_NE(error.find("floors"), std::string::npos);
  EXPECT_THROW(GenerateBuilding(options), InputError);
}

// The two styles differ clearly: an atrium and handrails only in offices, two or three lifts
// there and one in the rooms style; narrower corridors, smaller floors and more clutter per room
// in the rooms style.
TEST(BuildingGenerator, StylesDiffer) {
  const GeneratedFloor office = GenerateBuildingFloors(Options(BuildingStyle::kOffice, 5, 1))[0];
  const GeneratedFloor rooms = GenerateBuildingFloors(Options(BuildingStyle::kRooms, 5, 1))[0];
  const auto count_openings = [](const FloorPlan& p, OpeningKind kind) {
    return std::count_if(p.openings.begin(), p.openings.end(),
                         [&](const Opening& o) { return o.kind == kind; });
  };
  const auto count_objects = [](const FloorPlan& p, ObjectKind kind) {
    return std::count_if(p.objects.begin(), p.objects.end(),
                         [&](const FloorObject& o) { return o.kind == kind; });
  };
  EXPECT_GE(count_openings(office.plan, OpeningKind::kLift), 2);
  EXPECT_EQ(count_openings(rooms.plan, OpeningKind::kLift), 1);
  EXPECT_GE(count_objects(office.plan, ObjectKind::kHandrail), 4);
  EXPECT_GE(count_objects(office.plan, ObjectKind::kPillar), 4);
  EXPECT_EQ(count_objects(rooms.plan, ObjectKind::kHandrail), 0);
  EXPECT_GT(GrossAreaM2(office.plan), GrossAreaM2(rooms.plan));
}

// Every style builds all four surface classes where a survey reaches them (at the radar's
// 0.35 m): lift doors, doors, and glass whose sill is below it; and each uses its own
// constructions for them (a building of the other style is an unseen building).
TEST(BuildingGenerator, EveryStyleHasEverySurfaceClassInItsOwnVariants) {
  std::map<BuildingStyle, std::set<std::string>> constructions;
  for (BuildingStyle style : {BuildingStyle::kOffice, BuildingStyle::kRooms}) {
    for (uint64_t seed = 1; seed <= 10; ++seed) {
      const std::vector<FloorPlan> plans = GenerateBuilding(Options(style, seed));
      int lifts = 0, doors = 0, low_glass = 0;
      for (const FloorPlan& plan : plans) {
        for (const Opening& o : plan.openings) {
          lifts += o.kind == OpeningKind::kLift ? 1 : 0;
          doors += o.kind == OpeningKind::kDoor && !o.open ? 1 : 0;
          const bool glazed = o.kind == OpeningKind::kGlass || o.kind == OpeningKind::kWindow;
          low_glass += glazed && o.sill < 0.3 && o.sill + o.height > 0.4 ? 1 : 0;
          if (!o.open) constructions[style].insert(o.construction);
        }
        for (const Wall& w : plan.walls) {
          if (w.construction.find("glass") != std::string::npos) ++low_glass;
          constructions[style].insert(w.construction);
        }
      }
      EXPECT_GE(lifts, static_cast<int>(plans.size())) << ToString(style) << " seed " << seed;
      EXPECT_GE(doors, 4) << ToString(style) << " seed " << seed;
      EXPECT_GE(low_glass, 1) << ToString(style) << " seed " << seed;
    }
  }
  // No door, glass, lift or wall construction of one style in the other.
  for (const std::string& name : constructions[BuildingStyle::kOffice]) {
    EXPECT_EQ(constructions[BuildingStyle::kRooms].count(name), 0u) << name;
  }
  EXPECT_TRUE(constructions[BuildingStyle::kOffice].count("fire_door_fd60"));
  EXPECT_TRUE(constructions[BuildingStyle::kRooms].count("fire_door_fd30"));
  EXPECT_TRUE(constructions[BuildingStyle::kRooms].count("painted_steel_lift_door"));
}

struct StyleCase {
  BuildingStyle style;
  double min_area_m2, max_area_m2;  // gross, a floor
};

class HundredSeeds : public ::testing::TestWithParam<StyleCase> {};

// 100 buildings of 4 floors: valid plans, tiled layouts, every room reachable through doors,
// gross floor areas in the style's range (office ~275 m^2, rooms ~200 m^2 a floor). Checks
// floor seed % 4 of each building, or every floor.
void CheckHundredBuildings(const StyleCase& c, bool every_floor) {
  const ConstructionLibrary library = config::LoadBundledConstructionLibrary();
  double min_area = 1e9, max_area = 0, total = 0;
  int floors = 0;
  for (uint64_t seed = 0; seed < 100; ++seed) {
    const std::vector<GeneratedFloor> building = GenerateBuildingFloors(Options(c.style, seed));
    for (size_t level = 0; level < building.size(); ++level) {
      if (!every_floor && level != seed % building.size()) continue;
      const GeneratedFloor& floor = building[level];
      ASSERT_EQ(CheckFloor(floor, library), "") << "seed " << seed;
      const double area = GrossAreaM2(floor.plan);
      min_area = std::min(min_area, area), max_area = std::max(max_area, area);
      total += area, ++floors;
    }
  }
  EXPECT_GE(min_area, c.min_area_m2);
  EXPECT_LE(max_area, c.max_area_m2);
  std::printf("%s: gross floor area %.1f to %.1f m^2, mean %.1f over %d floors\n",
              ToString(c.style), min_area, max_area, total / floors, floors);
}

TEST_P(HundredSeeds, OneFloorEachValidConnectedAndSized) {
  CheckHundredBuildings(GetParam(), false);
}

TEST_P(HundredSeeds, SlowEveryFloorValidConnectedAndSized) {
  CheckHundredBuildings(GetParam(), true);
}

INSTANTIATE_TEST_SUITE_P(Styles, HundredSeeds,
                         ::testing::Values(StyleCase{BuildingStyle::kOffice, 250, 300},
                                           StyleCase{BuildingStyle::kRooms, 180, 220}),
                         [](const auto& info) { return std::string(ToString(info.param.style)); });

}  // namespace
}  // namespace millimap
