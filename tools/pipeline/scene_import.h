#pragma once
// A scene file made from outside data (`millimap scene import`):
//   a ROS map: its occupied cells vectorised into a floor plan of walls
//              (sim/scene/io/ros_map_import.h), checked against the library and against the map
//              (the occupied-cell IoU of the plan's raster on the map's grid, logged);
//   a mesh:    whatever assimp reads, with a table from part names to constructions, written as
//              a mesh-scene YAML (sim/scene/io/mesh_scene_io.h).
// Every scene-taking command reads either kind through LoadSceneMesh.

#include <string>

#include "sim/scene/io/ros_map_import.h"
#include "sim/scene/model/construction.h"

namespace millimap::pipeline {

struct SceneImportOptions {
  std::string map;                  // ROS map YAML, or
  std::string mesh;                 // a mesh file with
  std::string materials;            // its material table
  std::string out;                  // scene YAML to write
  RosMapImportOptions map_options;  // its name, when left at the default: the map's file stem
  std::string up_axis = "z";        // the mesh's: z or y (glTF)
  double scale = 1.0;               // the mesh's file units to metres
};

struct MapSceneImport {
  RosMapImportStats stats;  // walls, objects, blobs kept and dropped
  size_t triangles = 0;     // of the extruded plan
  double occupied_iou = 0;  // of the plan's raster against the map, on the map's grid
};

// Writes `out` from the map. InputError naming the flag for an unknown construction or a map
// that does not load.
MapSceneImport ImportMapScene(const SceneImportOptions& options,
                              const ConstructionLibrary& library);

// Writes `out` from the mesh and its table. InputError naming the flag for a missing table, a
// bad up axis or scale, or a part the table does not name.
void ImportMeshScene(const SceneImportOptions& options, const ConstructionLibrary& library);

}  // namespace millimap::pipeline
