// `millimap scene generate`: a procedurally generated building, one floor-plan YAML per floor
// (floor_0.yaml, floor_1.yaml, ...), each written atomically.

#include <memory>
#include <string>
#include <vector>

#include "sim/core/atomic_file.h"
#include "sim/core/error.h"
#include "sim/core/log.h"
#include "sim/scene/floor_plan_io.h"
#include "sim/scene/generator/building_generator.h"
#include "tools/commands/commands.h"

namespace millimap::tools {
namespace {

struct SceneGenerateFlags {
  std::string style = "office";
  int floors = 4;
  uint64_t seed = 0;
  std::string out;
};

void RunSceneGenerate(const SceneGenerateFlags& flags) {
  GeneratorOptions options;
  RequireInput(ParseBuildingStyle(flags.style, &options.style), "flag '--style'",
               "expected office or rooms, got '" + flags.style + "'");
  options.floors = flags.floors;
  options.seed = flags.seed;
  std::string error;
  RequireInput(options.IsValid(&error), "flag '--floors'", error);
  const std::vector<FloorPlan> plans = GenerateBuilding(options);
  CreateDirectories(flags.out);
  for (const FloorPlan& plan : plans) {
    const std::string path = flags.out + "/floor_" + std::to_string(plan.level) + ".yaml";
    SaveFloorPlan(path, plan);
    MM_LOG_INFO("wrote {} ({} walls, {} openings, {} objects)", path, plan.walls.size(),
                plan.openings.size(), plan.objects.size());
  }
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
  cmd->add_option("--out", flags->out, "Output directory (created if missing)")->required();
  cmd->callback([flags, &context] {
    RunSceneGenerate(*flags);
    context.exit_code = 0;
  });
}

}  // namespace millimap::tools
