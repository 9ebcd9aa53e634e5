#include "sim/scene/generator/building_generator.h"

#include <string>

#include "sim/core/error.h"
#include "sim/scene/generator/office_style.h"
#include "sim/scene/generator/rooms_style.h"

namespace millimap {

std::vector<GeneratedFloor> GenerateBuildingFloors(const GeneratorOptions& options) {
  std::string error;
  RequireInput(options.IsValid(&error), "building generator", error);
  std::vector<GeneratedFloor> floors;
  if (options.style == BuildingStyle::kOffice) {
    const OfficeBuilding building = DrawOfficeBuilding(options.seed);
    for (int level = 0; level < options.floors; ++level) {
      floors.push_back(GenerateOfficeFloor(building, options.seed, level));
    }
  } else {
    const RoomsBuilding building = DrawRoomsBuilding(options.seed);
    for (int level = 0; level < options.floors; ++level) {
      floors.push_back(GenerateRoomsFloor(building, options.seed, level));
    }
  }
  return floors;
}

std::vector<FloorPlan> GenerateBuilding(const GeneratorOptions& options) {
  std::vector<FloorPlan> plans;
  for (GeneratedFloor& floor : GenerateBuildingFloors(options)) {
    plans.push_back(std::move(floor.plan));
  }
  return plans;
}

}  // namespace millimap
