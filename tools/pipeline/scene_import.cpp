#include "tools/pipeline/scene_import.h"

#include <cmath>
#include <filesystem>

#include "sim/core/error.h"
#include "sim/core/log.h"
#include "sim/core/ros_map_io.h"
#include "sim/scene/io/floor_plan_io.h"
#include "sim/scene/io/mesh_import.h"
#include "sim/scene/io/mesh_scene_io.h"
#include "sim/scene/mesh/extrude.h"
#include "sim/scene/truth/ground_truth.h"
#include "tools/config/mesh_material_config.h"

namespace millimap::pipeline {

MapSceneImport ImportMapScene(const SceneImportOptions& flags, const ConstructionLibrary& library) {
  library.Require(flags.map_options.construction, "--construction");
  const RosMap map = LoadRosMap(flags.map);
  RosMapImportOptions options = flags.map_options;
  if (options.name == RosMapImportOptions{}.name) {
    options.name = std::filesystem::path(flags.map).stem().string();
  }
  MapSceneImport result;
  const FloorPlan plan = ImportRosMap(map, options, &result.stats);
  ValidateFloorPlan(plan, library, flags.out);
  // How well the plan reproduces the map: IoU of the occupied cells on the map's grid.
  const TriangleMesh mesh = ExtrudeFloorPlan(plan, library);
  result.triangles = mesh.num_triangles();
  result.occupied_iou =
      OccupiedIoU(RasteriseGroundTruth(mesh, OptionsOnGridOf(map)).occupancy, map);
  SaveFloorPlan(flags.out, plan);
  MM_LOG_INFO(
      "{}: {} walls, {} objects from {} blobs ({} dropped as speckle); {} triangles; "
      "occupied-cell IoU with the map {:.3f}; wrote {}",
      flags.map, result.stats.walls, result.stats.objects, result.stats.blobs_kept,
      result.stats.blobs_dropped, result.triangles, result.occupied_iou, flags.out);
  return result;
}

void ImportMeshScene(const SceneImportOptions& flags, const ConstructionLibrary& library) {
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

}  // namespace millimap::pipeline
