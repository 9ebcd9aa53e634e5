#pragma once
// A building's own constructions, drawn from the spreads of the library's (construction_spread.h):
// for each construction with a spread that the floors use, `variants` constructions are drawn
// once per building, named "<construction>_d<k>" (k from 1), and every wall, opening and object
// built of it is given one of them, the same choice on every platform for a seed. So a building's
// doors are several leaves within the standards' ranges, and another building's are others.
// The extruded geometry (a wall's thickness) stays the plan's; the layers are what the radar's
// layered response reads.

#include <cstdint>
#include <vector>

#include "sim/core/random.h"
#include "sim/scene/model/construction.h"
#include "sim/scene/model/floor_plan.h"

namespace millimap {

// A construction named `name` with `base`'s class, lidar surface and roughness and the layers
// of one of `spread`'s build-ups (uniform), each thickness drawn uniformly from its range or
// choices, rounded to 0.1 mm (the precision a build-up is specified to).
Construction DrawConstruction(const Construction& base, const ConstructionSpread& spread,
                              const std::string& name, Random* random);

// Draws the building's variants (Random(seed, kBuildingConstructionStream)), renames the floors'
// elements to them, and returns them (construction order by name, then k). InputError when
// `variants` < 1 or a floor names a construction the library lacks.
std::vector<Construction> DrawBuildingConstructions(const ConstructionLibrary& library,
                                                    int variants, uint64_t seed,
                                                    std::vector<FloorPlan>* floors);

constexpr uint64_t kBuildingConstructionStream = 0xC0457;

}  // namespace millimap
