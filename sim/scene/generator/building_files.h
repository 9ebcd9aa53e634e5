#pragma once
// A generated building on disk: one floor-plan YAML per floor, the form `scene generate`
// writes and every scene loader reads.

#include <string>
#include <vector>

#include "sim/scene/generator/generator_options.h"
#include "sim/scene/model/floor_plan.h"

namespace millimap {

// Generates the building of `options` and saves each floor atomically as
// dir/floor_<level>.yaml (creating `dir`); returns their paths, level 0 first. Throws
// InputError when the options are not valid, IoError when a file cannot be written.
std::vector<std::string> SaveGeneratedBuilding(const GeneratorOptions& options,
                                               const std::string& dir);

// Saves `plans` the same way: dir/floor_<level>.yaml each, atomically, `dir` created.
std::vector<std::string> SaveBuildingFloors(const std::vector<FloorPlan>& plans,
                                            const std::string& dir);

}  // namespace millimap
