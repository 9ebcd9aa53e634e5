#include "tools/commands/scene_inputs.h"

#include <filesystem>

#include "tools/config/construction_config.h"

namespace millimap::tools {

ConstructionLibrary SceneConstructionLibrary(const std::string& path) {
  return path.empty() ? config::LoadBundledConstructionLibrary()
                      : config::LoadConstructionLibrary(path);
}

std::string LabelImagePath(const std::string& map_yaml_path) {
  const std::filesystem::path p(map_yaml_path);
  return (p.parent_path() / (p.stem().string() + "_labels.png")).string();
}

}  // namespace millimap::tools
