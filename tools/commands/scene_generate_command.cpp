// `millimap scene generate`: a procedurally generated building, one floor-plan YAML per floor
// (floor_0.yaml, floor_1.yaml, ...), each written atomically; with --draw-constructions K, the
// building's own constructions beside them (tools/pipeline/generated_building.h).

#include <memory>
#include <string>
#include <vector>

#include "sim/core/error.h"
#include "sim/scene/generator/building_generator.h"
#include "tools/commands/commands.h"
#include "tools/commands/scene_inputs.h"
#include "tools/config/construction_config.h"
#include "tools/pipeline/generated_building.h"

namespace millimap::tools {
namespace {

struct SceneGenerateFlags {
  std::string style = "office";
  int floors = 4;
  uint64_t seed = 0;
  int draw_constructions = 0;
  std::string constructions;
  std::string out;
};

void RunSceneGenerate(const SceneGenerateFlags& flags) {
  RequireInput(flags.draw_constructions >= 0, "--draw-constructions",
               "expected 0 (the library's constructions as they are) or more variants");
  const GeneratorOptions options = GeneratorOptionsFromFlags(flags.style, flags.floors, flags.seed);
  SaveBuilding(GenerateBuilding(options), flags.out,
               config::LoadConstructionLibraryOrBundled(flags.constructions),
               flags.draw_constructions, flags.seed);
}

}  // namespace

void AddSceneGenerateCommand(CLI::App& app, CommandContext& context) {
  CLI::App* scene = CommandGroup(app, "scene", "Scenes: generate, import, raster and show");
  CLI::App* cmd = scene->add_subcommand(
      "generate", "Generate a building procedurally: one floor-plan YAML per floor");
  auto flags = std::make_shared<SceneGenerateFlags>();
  cmd->add_option("--style", flags->style,
                  "Building style: office (~275 m^2 a floor, atrium, "
                  "lifts) or rooms (~200 m^2 a floor, rooms and suites)")
      ->capture_default_str();
  cmd->add_option("--floors", flags->floors, "Number of floors (1 to 100)")->capture_default_str();
  cmd->add_option("--seed", flags->seed, "Seed of every random draw")->capture_default_str();
  cmd->add_option("--draw-constructions", flags->draw_constructions,
                  "Draw this many variants of each construction that has a spread "
                  "(configs/constructions.yaml: layer counts and thicknesses within the "
                  "standards' ranges) for this building, written as constructions.yaml beside "
                  "the floors, which name it; 0: the library's constructions as they are")
      ->capture_default_str();
  cmd->add_option("--constructions", flags->constructions,
                  "Construction library to build from (default: the bundled one)");
  cmd->add_option("--out", flags->out, "Output directory (created if missing)")->required();
  cmd->callback([flags, &context] {
    RunSceneGenerate(*flags);
    context.exit_code = 0;
  });
}

}  // namespace millimap::tools
