#pragma once
// One entry point for every scene file: a floor-plan YAML (schema: scenes/README.md), extruded
// into walls, openings, objects and slabs; or a mesh-scene YAML (schema:
// sim/scene/io/mesh_scene_io.h) naming a mesh file and its material table; or a ROS map_server map
// YAML, vectorised into walls (ImportRosMap with default options) and extruded. A file with a
// top-level `mesh` key is a mesh scene, one with `image` and `resolution` a ROS map; anything
// else is read as a floor plan.

#include <string>

#include "sim/scene/mesh/triangle_mesh.h"
#include "sim/scene/model/construction.h"

namespace millimap {

// The scene's triangles, each tagged with its construction, element and the construction's
// semantic class. InputError for a bad file, a mesh assimp cannot read, or a construction that
// `library` lacks.
TriangleMesh LoadSceneMesh(const std::string& path, const ConstructionLibrary& library);

// The construction library a floor plan names for itself (its `constructions` key), resolved
// against the plan's folder; empty for a plan without one, a mesh scene or a ROS map.
std::string SceneConstructionsFile(const std::string& path);

}  // namespace millimap
