#pragma once
// What the `scene` subcommands share: the construction library they check plans against, and
// a scene file read into a mesh.

#include <string>

#include "sim/scene/construction.h"
#include "sim/scene/floor_plan.h"
#include "sim/scene/triangle_mesh.h"

namespace millimap::tools {

// The construction library: `path` if given, else the bundled configs/constructions.yaml.
ConstructionLibrary SceneConstructionLibrary(const std::string& path);

// A floor-plan YAML loaded, validated against `library` and extruded.
TriangleMesh LoadSceneMesh(const std::string& scene_path, const ConstructionLibrary& library);

// The path of the label image written beside a ground-truth map: "dir/gt.yaml" ->
// "dir/gt_labels.png".
std::string LabelImagePath(const std::string& map_yaml_path);

}  // namespace millimap::tools
