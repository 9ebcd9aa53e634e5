#pragma once
// The procedural building generator: a building of one style, as one FloorPlan per floor.
// Every draw comes from millimap::Random streams of options.seed (stream 0: what the floors
// share, such as the footprint; stream 1 + level: that floor's interior), so the same options
// give the same plans, byte for byte, on every platform.
//
// Floors of one building share the style, the outer footprint and (office) the core, corridor
// and atrium; their rooms, doors, panes and furniture differ. Every room has at least one door
// (open or closed; a closed door is a solid panel for the sensors but counts as passable for
// reachability), and every room is reachable from the corridors through doors wide enough for
// the robot's route (0.84 m and up; tests/sim/scene/generator/robot_reach_test.cpp, with every
// door open). The route itself stops at closed doors, as a robot does.

#include <vector>

#include "sim/scene/generator/floor_layout.h"
#include "sim/scene/generator/generator_options.h"
#include "sim/scene/model/floor_plan.h"

namespace millimap {

// The floors, level 0 first. Throws InputError when the options are not valid.
std::vector<FloorPlan> GenerateBuilding(const GeneratorOptions& options);

// The same floors with the layouts they came from (rooms, corridors), for tests and tools.
std::vector<GeneratedFloor> GenerateBuildingFloors(const GeneratorOptions& options);

}  // namespace millimap
