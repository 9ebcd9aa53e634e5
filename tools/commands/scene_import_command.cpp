// `millimap scene import --map X.yaml | --mesh F --materials T.yaml --out SCENE.yaml ...`: a scene
// file made from a ROS map or from a mesh and a material table (tools/pipeline/scene_import.h).

#include <memory>
#include <string>

#include "sim/core/error.h"
#include "tools/commands/commands.h"
#include "tools/config/construction_config.h"
#include "tools/pipeline/scene_import.h"

namespace millimap::tools {
namespace {

struct ImportFlags {
  pipeline::SceneImportOptions options;
  std::string constructions;  // empty: the bundled library
};

}  // namespace

void AddSceneImportCommand(CLI::App& app, CommandContext& /*context*/) {
  CLI::App* scene = CommandGroup(app, "scene", "Scenes: generate, import, raster and show");
  CLI::App* cmd = scene->add_subcommand(
      "import", "Make a scene from a ROS map (--map) or from a mesh and a material table (--mesh)");
  auto flags = std::make_shared<ImportFlags>();
  CLI::Option* map =
      cmd->add_option("--map", flags->options.map, "ROS map YAML (map_server format)");
  CLI::Option* mesh = cmd->add_option(
      "--mesh", flags->options.mesh, "Mesh file (OBJ, PLY, glTF, STL, ...: whatever assimp reads)");
  map->excludes(mesh);
  cmd->add_option("--materials", flags->options.materials,
                  "With --mesh: table from part names to constructions (e.g. "
                  "configs/mesh_materials.yaml)")
      ->needs(mesh);
  cmd->add_option("--out", flags->options.out, "Scene YAML to write")->required();
  cmd->add_option("--constructions", flags->constructions,
                  "Construction library YAML (default: the bundled configs/constructions.yaml)");
  cmd->add_option("--construction", flags->options.map_options.construction,
                  "With --map: construction of every wall")
      ->capture_default_str();
  cmd->add_option("--height", flags->options.map_options.wall_height, "With --map: wall height, m")
      ->capture_default_str();
  cmd->add_option("--min-blob-area", flags->options.map_options.min_blob_area,
                  "With --map: drop occupied blobs smaller than this, m^2")
      ->capture_default_str();
  cmd->add_option("--bridge-gap", flags->options.map_options.bridge_gap,
                  "With --map: join occupied cells up to this far apart before vectorising, m")
      ->capture_default_str();
  cmd->add_option("--simplify", flags->options.map_options.simplify_tolerance,
                  "With --map: Douglas-Peucker tolerance of the wall centre lines, pixels")
      ->capture_default_str();
  cmd->add_option("--up-axis", flags->options.up_axis, "With --mesh: the file's up axis (glTF: y)")
      ->check(CLI::IsMember({"z", "y"}))
      ->capture_default_str();
  cmd->add_option("--scale", flags->options.scale,
                  "With --mesh: file units to metres (0.001 for mm)")
      ->capture_default_str();
  cmd->callback([flags] {
    const pipeline::SceneImportOptions& o = flags->options;
    if (o.map.empty() == o.mesh.empty()) {
      throw InputError("scene import: give either --map X.yaml or --mesh F --materials T.yaml");
    }
    const ConstructionLibrary library =
        config::LoadConstructionLibraryOrBundled(flags->constructions);
    if (!o.map.empty()) {
      pipeline::ImportMapScene(o, library);
    } else {
      pipeline::ImportMeshScene(o, library);
    }
  });
}

}  // namespace millimap::tools
