#include "tools/commands/scene_inputs.h"

#include <filesystem>

#include "sim/core/error.h"

namespace millimap::tools {

std::string LabelImagePath(const std::string& map_yaml_path) {
  const std::filesystem::path p(map_yaml_path);
  return (p.parent_path() / (p.stem().string() + "_labels.png")).string();
}

GeneratorOptions GeneratorOptionsFromFlags(const std::string& style, int floors, uint64_t seed) {
  GeneratorOptions options;
  RequireInput(ParseBuildingStyle(style, &options.style), "flag '--style'",
               "expected office or rooms, got '" + style + "'");
  options.floors = floors;
  options.seed = seed;
  std::string error;
  RequireInput(options.IsValid(&error), "flag '--floors'", error);
  return options;
}

}  // namespace millimap::tools
