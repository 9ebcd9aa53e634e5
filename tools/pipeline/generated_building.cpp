#include "tools/pipeline/generated_building.h"

#include "sim/core/atomic_file.h"
#include "sim/core/log.h"
#include "sim/scene/generator/building_constructions.h"
#include "sim/scene/generator/building_files.h"
#include "tools/config/construction_config.h"

namespace millimap {

SavedBuilding SaveBuilding(std::vector<FloorPlan> plans, const std::string& dir,
                           ConstructionLibrary library, int variants, uint64_t seed) {
  SavedBuilding saved;
  if (variants > 0) {
    const std::vector<Construction> drawn =
        DrawBuildingConstructions(library, variants, seed, &plans);
    for (const Construction& c : drawn) {
      MM_LOG_DEBUG("drew {}", c.ToString());
      library.Add(c);
    }
    CreateDirectories(dir);
    WriteFileAtomic(dir + "/" + kBuildingConstructionsFile,
                    config::ConstructionLibraryToYaml(library));
    for (FloorPlan& plan : plans) plan.constructions = kBuildingConstructionsFile;
    MM_LOG_INFO("wrote {}/{} ({} drawn constructions)", dir, kBuildingConstructionsFile,
                drawn.size());
  }
  saved.floors = SaveBuildingFloors(plans, dir);
  saved.library = std::move(library);
  return saved;
}

}  // namespace millimap
