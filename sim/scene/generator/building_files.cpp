#include "sim/scene/generator/building_files.h"

#include "sim/core/atomic_file.h"
#include "sim/core/log.h"
#include "sim/scene/generator/building_generator.h"
#include "sim/scene/io/floor_plan_io.h"

namespace millimap {

std::vector<std::string> SaveGeneratedBuilding(const GeneratorOptions& options,
                                               const std::string& dir) {
  return SaveBuildingFloors(GenerateBuilding(options), dir);
}

std::vector<std::string> SaveBuildingFloors(const std::vector<FloorPlan>& plans,
                                            const std::string& dir) {
  CreateDirectories(dir);
  std::vector<std::string> paths;
  for (const FloorPlan& plan : plans) {
    paths.push_back(dir + "/floor_" + std::to_string(plan.level) + ".yaml");
    SaveFloorPlan(paths.back(), plan);
    MM_LOG_INFO("wrote {} ({} walls, {} openings, {} objects)", paths.back(), plan.walls.size(),
                plan.openings.size(), plan.objects.size());
  }
  return paths;
}

}  // namespace millimap
