// `millimap scene import`: makes a scene file from outside data.
//   --map X.yaml: a ROS map's occupied cells vectorised into a floor plan of walls
//                 (sim/scene/io/ros_map_import.h);
//   --mesh F --materials T.yaml: a mesh (whatever assimp reads) and a table from part names to
//                 constructions, written as a mesh-scene YAML (sim/scene/io/mesh_scene_io.h).
// Every scene-taking command reads either kind through LoadSceneMesh.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "sim/core/error.h"
#include "sim/core/log.h"
#include "sim/core/ros_map_io.h"
#include "sim/scene/io/floor_plan_io.h"
#include "sim/scene/io/mesh_import.h"
#include "sim/scene/io/mesh_scene_io.h"
#include "sim/scene/io/ros_map_import.h"
#include "sim/scene/mesh/extrude.h"
#include "sim/scene/truth/ground_truth.h"
#include "tools/commands/commands.h"
#include "tools/commands/scene_inputs.h"
#include "tools/config/mesh_material_config.h"

namespace millimap::tools {
namespace {

struct SceneImportFlags {
  std::string map;            // ROS map YAML, or
  std::string mesh;           // mesh file with
  std::string materials;      // its material table
  std::string out;
  std::string constructions;  // empty: the bundled library
  RosMapImportOptions map_options;
  std::string up_axis = "z";
  double scale = 1.0;
};

void ImportMap(const SceneImportFlags& flags, const ConstructionLibrary& library) {
  library.Require(flags.map_options.construction, "--construction");
  const RosMap map = LoadRosMap(flags.map);
  RosMapImportOptions options = flags.map_options;
  if (options.name == RosMapImportOptions{}.name) {
    options.name = std::filesystem::path(flags.map).stem().string();
  }
  RosMapImportStats stats;
  const FloorPlan plan = ImportRosMap(map, options, &stats);
  ValidateFloorPlan(plan, library, flags.out);
  // How well the plan reproduces the map: IoU of the occupied cells on the map's grid.
  const TriangleMesh mesh = ExtrudeFloorPlan(plan, library);
  const double iou = OccupiedIoU(RasteriseGroundTruth(mesh, OptionsOnGridOf(map)).occupancy, map);
  SaveFloorPlan(flags.out, plan);
  MM_LOG_INFO("{}: {} walls, {} objects from {} blobs ({} dropped as speckle); {} triangles; "
              "occupied-cell IoU with the map {:.3f}; wrote {}",
              flags.map, stats.walls, stats.objects, stats.blobs_kept, stats.blobs_dropped,
              mesh.num_triangles(), iou, flags.out);
}

void ImportMesh(const SceneImportFlags& flags, const ConstructionLibrary& library) {
  if (flags.materials.empty()) throw InputError("--mesh needs --materials TABLE.yaml");
  MeshImportOptions options;
  if (!ParseUpAxis(flags.up_axis, &options.up_axis)) {
    throw InputError("--up-axis: expected z or y, got '" + flags.up_axis + "'");
  }
  if (!(flags.scale > 0.0) || !std::isfinite(flags.scale)) {
    throw InputError("--scale: expected a positive number (file units to metres), got " +
                     std::to_string(flags.scale));
  }
  options.scale = flags.scale;
  const MeshMaterialTable table = config::LoadMeshMaterialTable(flags.materials);
  TriangleMesh mesh = LoadMesh(flags.mesh, table, options);
  AssignSemanticClasses(library, flags.materials, &mesh);
  SaveMeshScene(flags.out, flags.mesh, flags.materials, options);
  MM_LOG_INFO("{}: {} triangles, {} elements, {} constructions; wrote {}", flags.mesh,
              mesh.num_triangles(), mesh.element_ids.size(), mesh.construction_names.size(),
              flags.out);
}

}  // namespace

void AddSceneImportCommand(CLI::App& app, CommandContext& /*context*/) {
  CLI::App* scene = CommandGroup(app, "scene", "Scenes: generate, import, raster and show");
  CLI::App* cmd = scene->add_subcommand(
      "import", "Make a scene from a ROS map (--map) or from a mesh and a material table (--mesh)");
  auto flags = std::make_shared<SceneImportFlags>();
  CLI::Option* map = cmd->add_option("--map", flags->map, "ROS map YAML (map_server format)");
  CLI::Option* mesh = cmd->add_option(
      "--mesh", flags->mesh, "Mesh file (OBJ, PLY, glTF, STL, ...: whatever assimp reads)");
  map->excludes(mesh);
  cmd->add_option("--materials", flags->materials,
                  "With --mesh: table from part names to constructions (e.g. "
                  "configs/mesh_materials.yaml)")
      ->needs(mesh);
  cmd->add_option("--out", flags->out, "Scene YAML to write")->required();
  cmd->add_option("--constructions", flags->constructions,
                  "Construction library YAML (default: the bundled configs/constructions.yaml)");
  cmd->add_option("--construction", flags->map_options.construction,
                  "With --map: construction of every wall")
      ->capture_default_str();
  cmd->add_option("--height", flags->map_options.wall_height, "With --map: wall height, m")
      ->capture_default_str();
  cmd->add_option("--min-blob-area", flags->map_options.min_blob_area,
                  "With --map: drop occupied blobs smaller than this, m^2")
      ->capture_default_str();
  cmd->add_option("--bridge-gap", flags->map_options.bridge_gap,
                  "With --map: join occupied cells up to this far apart before vectorising, m")
      ->capture_default_str();
  cmd->add_option("--simplify", flags->map_options.simplify_tolerance,
                  "With --map: Douglas-Peucker tolerance of the wall centre lines, pixels")
      ->capture_default_str();
  cmd->add_option("--up-axis", flags->up_axis, "With --mesh: the file's up axis (glTF: y)")
      ->check(CLI::IsMember({"z", "y"}))
      ->capture_default_str();
  cmd->add_option("--scale", flags->scale, "With --mesh: file units to metres (0.001 for mm)")
      ->capture_default_str();
  cmd->callback([flags] {
    if (flags->map.empty() == flags->mesh.empty()) {
      throw InputError("scene import: give either --map X.yaml or --mesh F --materials T.yaml");
    }
    const ConstructionLibrary library = SceneConstructionLibrary(flags->constructions);
    if (!flags->map.empty()) {
      ImportMap(*flags, library);
    } else {
      ImportMesh(*flags, library);
    }
  });
}

}  // namespace millimap::tools
