#include "sim/scene/io/scene_loader.h"

#include <filesystem>

#include "sim/core/config_node.h"
#include "sim/core/ros_map_io.h"
#include "sim/scene/io/floor_plan_io.h"
#include "sim/scene/io/mesh_import.h"
#include "sim/scene/io/mesh_scene_io.h"
#include "sim/scene/io/ros_map_import.h"
#include "sim/scene/mesh/extrude.h"

namespace millimap {

TriangleMesh LoadSceneMesh(const std::string& path, const ConstructionLibrary& library) {
  const ConfigNode root = ConfigNode::LoadFile(path);
  if (IsMeshScene(root)) {
    const MeshSceneFile scene = ParseMeshScene(root);
    TriangleMesh mesh = LoadMesh(scene.mesh_path, scene.table, scene.options);
    // Name the file whose table chose the construction when the library lacks one.
    AssignSemanticClasses(library, scene.materials_path.empty() ? path : scene.materials_path,
                          &mesh);
    return mesh;
  }
  if (root.IsMap() && root.Has("image") && root.Has("resolution")) {
    // A ROS map_server map: vectorise its occupied cells into walls with the default options
    // (every wall concrete_block_plaster, 2.5 m high), as `willow-full.yaml` needs.
    const FloorPlan plan = ImportRosMap(LoadRosMap(path), RosMapImportOptions{});
    ValidateFloorPlan(plan, library, path);
    return ExtrudeFloorPlan(plan, library);
  }
  return ExtrudeFloorPlan(LoadValidFloorPlan(path, library), library);
}

std::string SceneConstructionsFile(const std::string& path) {
  const ConfigNode root = ConfigNode::LoadFile(path);
  if (!root.IsMap() || IsMeshScene(root) || !root.Has("constructions")) return "";
  const std::filesystem::path own = root.Require<std::string>("constructions");
  return own.is_absolute() ? own.string()
                           : (std::filesystem::path(path).parent_path() / own).string();
}

}  // namespace millimap
