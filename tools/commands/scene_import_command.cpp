// `millimap scene import --map X.yaml --out scene.yaml [--construction NAME]`: a ROS map's
// occupied cells vectorised into a floor plan of walls (see sim/scene/ros_map_import.h).

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "sim/core/log.h"
#include "sim/core/ros_map_io.h"
#include "sim/scene/extrude.h"
#include "sim/scene/floor_plan_io.h"
#include "sim/scene/ground_truth.h"
#include "sim/scene/ros_map_import.h"
#include "tools/commands/commands.h"
#include "tools/commands/scene_inputs.h"

namespace millimap::tools {

void AddSceneImportCommand(CLI::App& app, CommandContext& /*context*/) {
  CLI::App* scene = CommandGroup(app, "scene", "Floor plans and scenes: import, raster, show");
  CLI::App* cmd = scene->add_subcommand("import", "Vectorise a ROS map (map_server YAML) into a floor plan");
  struct Flags {
    std::string map, out, constructions;
    RosMapImportOptions options;
  };
  auto flags = std::make_shared<Flags>();
  cmd->add_option("--map", flags->map, "ROS map YAML (map_server format)")->required();
  cmd->add_option("--out", flags->out, "Floor-plan YAML to write")->required();
  cmd->add_option("--construction", flags->options.construction,
                  "Construction of every wall (name in the construction library)")
      ->capture_default_str();
  cmd->add_option("--height", flags->options.wall_height, "Wall and ceiling height, m")
      ->capture_default_str();
  cmd->add_option("--min-blob-area", flags->options.min_blob_area,
                  "Drop occupied blobs smaller than this, m^2")
      ->capture_default_str();
  cmd->add_option("--bridge-gap", flags->options.bridge_gap,
                  "Join occupied cells up to this far apart before vectorising, m")
      ->capture_default_str();
  cmd->add_option("--simplify", flags->options.simplify_tolerance,
                  "Douglas-Peucker tolerance of the wall centre lines, pixels")
      ->capture_default_str();
  cmd->add_option("--constructions", flags->constructions,
                  "Construction library YAML (default: the bundled configs/constructions.yaml)");
  cmd->callback([flags] {
    const ConstructionLibrary library = SceneConstructionLibrary(flags->constructions);
    library.Require(flags->options.construction, "--construction");
    const RosMap map = LoadRosMap(flags->map);
    RosMapImportOptions options = flags->options;
    if (options.name == RosMapImportOptions{}.name) {
      options.name = std::filesystem::path(flags->map).stem().string();
    }
    RosMapImportStats stats;
    const FloorPlan plan = ImportRosMap(map, options, &stats);
    ValidateFloorPlan(plan, library, flags->out);
    // How well the plan reproduces the map: IoU of the occupied cells on the map's grid.
    const TriangleMesh mesh = ExtrudeFloorPlan(plan, library);
    const double iou = OccupiedIoU(RasteriseGroundTruth(mesh, OptionsOnGridOf(map)).occupancy, map);
    SaveFloorPlan(flags->out, plan);
    MM_LOG_INFO("{}: {} walls, {} objects from {} blobs ({} dropped as speckle); {} triangles; "
                "occupied-cell IoU with the map {:.3f}; wrote {}",
                flags->map, stats.walls, stats.objects, stats.blobs_kept, stats.blobs_dropped,
                mesh.num_triangles(), iou, flags->out);
  });
}

}  // namespace millimap::tools
