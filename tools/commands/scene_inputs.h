#pragma once
// What the `scene` subcommands share: the construction library they check scenes against.
// Scene files of every kind (floor plan, mesh scene, ROS map) load with LoadSceneMesh from
// sim/scene/scene_loader.h.

#include <string>

#include "sim/scene/construction.h"

namespace millimap::tools {

// The construction library: `path` if given, else the bundled configs/constructions.yaml.
ConstructionLibrary SceneConstructionLibrary(const std::string& path);

// The path of the label image written beside a ground-truth map: "dir/gt.yaml" ->
// "dir/gt_labels.png".
std::string LabelImagePath(const std::string& map_yaml_path);

}  // namespace millimap::tools
