#pragma once
// A generated building written with constructions of its own (`scene generate
// --draw-constructions K`): each construction with a spread in the library is drawn K times for
// this building (sim/scene/generator/building_constructions.h), the library with the drawn ones
// is written as dir/constructions.yaml, and every floor names it (its `constructions` key), so
// every command that loads the floors reads it.

#include <string>
#include <vector>

#include "sim/scene/model/construction.h"
#include "sim/scene/model/floor_plan.h"

namespace millimap {

inline constexpr const char* kBuildingConstructionsFile = "constructions.yaml";

struct SavedBuilding {
  std::vector<std::string> floors;  // dir/floor_<level>.yaml, level 0 first
  ConstructionLibrary library;      // what the floors are built of
};

// Saves `plans` in `dir`; with `variants` > 0, draws the building's constructions from `library`
// with `seed` first and writes them beside the floors. Files are written atomically.
SavedBuilding SaveBuilding(std::vector<FloorPlan> plans, const std::string& dir,
                           ConstructionLibrary library, int variants, uint64_t seed);

}  // namespace millimap
