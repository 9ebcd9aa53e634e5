#include "tools/commands/scene_inputs.h"

#include <filesystem>

#include "sim/scene/extrude.h"
#include "sim/scene/floor_plan_io.h"
#include "tools/config/construction_config.h"

namespace millimap::tools {

ConstructionLibrary SceneConstructionLibrary(const std::string& path) {
  return path.empty() ? config::LoadBundledConstructionLibrary()
                      : config::LoadConstructionLibrary(path);
}

TriangleMesh LoadSceneMesh(const std::string& scene_path, const ConstructionLibrary& library) {
  return ExtrudeFloorPlan(LoadValidFloorPlan(scene_path, library), library);
}

std::string LabelImagePath(const std::string& map_yaml_path) {
  const std::filesystem::path p(map_yaml_path);
  return (p.parent_path() / (p.stem().string() + "_labels.png")).string();
}

}  // namespace millimap::tools
