// Construction spreads (configs/constructions.yaml `spread`) and a building's drawn
// constructions (sim/scene/generator/building_constructions.h,
// tools/pipeline/generated_building.h).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "sim/core/config_node.h"
#include "sim/scene/generator/building_constructions.h"
#include "sim/scene/generator/building_generator.h"
#include "sim/scene/io/floor_plan_io.h"
#include "sim/scene/io/scene_loader.h"
#include "tests/support/input_error.h"
#include "tests/support/test_folder.h"
#include "tools/config/construction_config.h"
#include "tools/pipeline/generated_building.h"

namespace millimap {
namespace {

using ::testing::HasSubstr;

const std::string kBundled = std::string(MILLIMAP_SOURCE_DIR) + "/configs/constructions.yaml";

// Whether `c`'s layers fit one of `spread`'s build-ups: same materials in order, each thickness
// within its range or one of its choices (to the 0.1 mm the draw rounds to).
bool FitsSpread(const Construction& c, const ConstructionSpread& spread) {
  for (const BuildUpRange& b : spread.build_ups) {
    if (b.layers.size() != c.layers.size()) continue;
    bool fits = true;
    for (size_t i = 0; i < b.layers.size() && fits; ++i) {
      const LayerRange& r = b.layers[i];
      const double t = c.layers[i].thickness_m;
      fits = r.material == c.layers[i].material;
      if (!r.choices_m.empty()) {
        bool any = false;
        for (double choice : r.choices_m) any |= std::abs(choice - t) < 1e-9;
        fits = fits && any;
      } else {
        fits = fits && t >= r.min_m - 0.5e-4 && t <= r.max_m + 0.5e-4;
      }
    }
    if (fits) return true;
  }
  return false;
}

TEST(ConstructionSpreadTest, EveryWallDoorGlassAndLiftConstructionHasASpread) {
  const ConstructionLibrary library = config::LoadConstructionLibrary(kBundled);
  int with_spread = 0;
  for (const std::string& name : library.Names()) {
    const Construction& c = *library.Find(name);
    if (c.semantic_class == SemanticClass::kOther) {
      EXPECT_EQ(library.FindSpread(name), nullptr) << name << ": furniture is not drawn";
      continue;
    }
    ASSERT_NE(library.FindSpread(name), nullptr) << name;
    ++with_spread;
    // The construction's own build-up is one the spread allows.
    EXPECT_TRUE(FitsSpread(c, *library.FindSpread(name))) << c.ToString();
  }
  EXPECT_EQ(with_spread, 19);  // ten office constructions, nine rooms ones
}

TEST(ConstructionSpreadTest, DrawsAreSeededAndWithinTheirCitedRanges) {
  const ConstructionLibrary library = config::LoadConstructionLibrary(kBundled);
  const ConstructionSpread& doors = *library.FindSpread("hollow_wood_door");
  ASSERT_EQ(doors.build_ups.size(), 1u);
  // The leaf: 3 to 6 mm skins on a 23 to 38 mm core (35 to 44 mm leaves, EN 1529 makers).
  EXPECT_DOUBLE_EQ(doors.build_ups[0].layers[0].min_m, 0.003);
  EXPECT_DOUBLE_EQ(doors.build_ups[0].layers[1].max_m, 0.038);
  for (const std::string& name : library.Names()) {
    const ConstructionSpread* spread = library.FindSpread(name);
    if (spread == nullptr) continue;
    Random a(7, 1), b(7, 1), c(8, 1);
    std::set<double> totals;
    for (int i = 0; i < 50; ++i) {
      const Construction x = DrawConstruction(*library.Find(name), *spread, "x", &a);
      const Construction y = DrawConstruction(*library.Find(name), *spread, "x", &b);
      ASSERT_EQ(x.layers.size(), y.layers.size());
      for (size_t l = 0; l < x.layers.size(); ++l) {
        EXPECT_EQ(x.layers[l].thickness_m, y.layers[l].thickness_m) << name;
      }
      EXPECT_TRUE(FitsSpread(x, *spread)) << x.ToString();
      EXPECT_EQ(x.semantic_class, library.Find(name)->semantic_class);
      EXPECT_EQ(x.roughness_rms_m, library.Find(name)->roughness_rms_m);
      totals.insert(x.TotalThickness());
      DrawConstruction(*library.Find(name), *spread, "x", &c);
    }
    EXPECT_GE(totals.size(), 3u) << name << ": 50 draws should spread";
  }
}

TEST(ConstructionSpreadTest, ABuildingGetsItsOwnVariantsEveryElementUsingOne) {
  const ConstructionLibrary library = config::LoadConstructionLibrary(kBundled);
  GeneratorOptions g;
  g.style = BuildingStyle::kRooms;
  g.floors = 2;
  g.seed = 4;
  std::vector<FloorPlan> a = GenerateBuilding(g), b = GenerateBuilding(g), c = GenerateBuilding(g);
  const auto drawn_a = DrawBuildingConstructions(library, 3, 4, &a);
  const auto drawn_b = DrawBuildingConstructions(library, 3, 4, &b);
  const auto drawn_c = DrawBuildingConstructions(library, 3, 5, &c);
  ASSERT_EQ(drawn_a.size(), drawn_b.size());
  ConstructionLibrary with = library;
  for (size_t i = 0; i < drawn_a.size(); ++i) {
    EXPECT_EQ(drawn_a[i].ToString(), drawn_b[i].ToString());  // seeded
    with.Add(drawn_a[i]);
  }
  bool differs = false;
  for (size_t i = 0; i < drawn_a.size() && i < drawn_c.size(); ++i) {
    differs |= drawn_a[i].ToString() != drawn_c[i].ToString();
  }
  EXPECT_TRUE(differs) << "another building draws other variants";
  std::set<std::string> used;
  for (const FloorPlan& plan : a) {
    EXPECT_EQ(FloorPlanToYaml(plan), FloorPlanToYaml(b[&plan - a.data()]));
    ValidateFloorPlan(plan, with, plan.name);  // every name resolves
    for (const Wall& w : plan.walls) used.insert(w.construction);
    for (const Opening& o : plan.openings) used.insert(o.construction);
  }
  for (const std::string& name : used) {
    EXPECT_EQ(library.FindSpread(name), nullptr) << name << " should have been replaced";
  }
  EXPECT_GE(used.size(), 8u);
  EXPECT_THAT(testing::InputErrorOf([&] { DrawBuildingConstructions(library, 0, 1, &a); }),
              HasSubstr("at least 1"));
}

TEST(ConstructionSpreadTest, SavedBuildingNamesItsLibraryWhichLoadsBack) {
  const std::string dir = testing::TestFolder();
  GeneratorOptions g;
  g.floors = 1;
  g.seed = 2;
  const SavedBuilding saved =
      SaveBuilding(GenerateBuilding(g), dir, config::LoadConstructionLibrary(kBundled), 2, 2);
  ASSERT_EQ(saved.floors.size(), 1u);
  EXPECT_EQ(SceneConstructionsFile(saved.floors[0]),
            (std::filesystem::path(dir) / "constructions.yaml").string());
  const ConstructionLibrary own = config::LoadSceneConstructionLibrary(saved.floors[0]);
  EXPECT_EQ(own.Names(), saved.library.Names());
  for (const std::string& name : own.Names()) {
    EXPECT_EQ(own.Find(name)->ToString(), saved.library.Find(name)->ToString());
    EXPECT_EQ(own.Find(name)->lidar.reflectance, saved.library.Find(name)->lidar.reflectance);
  }
  EXPECT_GT(LoadSceneMesh(saved.floors[0], own).num_triangles(), 0u);
  // A floor without the key reads the bundled library.
  EXPECT_EQ(SceneConstructionsFile(std::string(MILLIMAP_SOURCE_DIR) + "/scenes/corridor.yaml"), "");
}

TEST(ConstructionSpreadTest, BadSpreadsNameTheKey) {
  const auto error = [](const std::string& spread) {
    return testing::InputErrorOf([&] {
      config::ParseConstructionLibrary(ConfigNode::FromString(
          "design_band_ghz: [77, 81]\nconstructions:\n  w:\n    class: wall\n"
          "    layers: [{material: concrete, thickness_mm: 100}]\n"
          "    lidar: {reflectance: 0.5}\n    roughness_rms_mm: 0.1\n    spread:\n" +
              spread,
          "t.yaml"));
    });
  };
  EXPECT_EQ(error("      - layers: [{material: concrete, thickness_mm: [100, 200]}]\n"), "");
  EXPECT_THAT(error("      - layers: [{material: concrete, thickness_mm: [200, 100]}]\n"),
              HasSubstr("min <= max"));
  EXPECT_THAT(error("      - layers: [{material: brick, thickness_mm: 100}]\n"),
              HasSubstr("brick"));
  EXPECT_THAT(error("      - layers: [{material: glass}]\n"), HasSubstr("thickness_choices_mm"));
  EXPECT_THAT(error("      - layers: [{material: glass, thickness_choices_mm: [4, 0]}]\n"),
              HasSubstr("thickness > 0"));
  EXPECT_THAT(error("      []\n"), HasSubstr("at least one build-up"));
}

}  // namespace
}  // namespace millimap
