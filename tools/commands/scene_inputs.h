#pragma once
// What the `scene` subcommands share: the construction library they check scenes against, and
// the generator's options from the flags.
// Scene files of every kind (floor plan, mesh scene, ROS map) load with LoadSceneMesh from
// sim/scene/io/scene_loader.h.

#include <cstdint>
#include <string>

#include "sim/scene/generator/generator_options.h"
#include "sim/scene/model/construction.h"

namespace millimap::tools {

// The construction library: `path` if given, else the bundled configs/constructions.yaml.
ConstructionLibrary SceneConstructionLibrary(const std::string& path);

// The path of the label image written beside a ground-truth map: "dir/gt.yaml" ->
// "dir/gt_labels.png".
std::string LabelImagePath(const std::string& map_yaml_path);

// The generator's options for a building of `style` ("office" or "rooms"), `floors` floors
// and `seed`. A bad style or floor count is an InputError naming the flag ('--style',
// '--floors').
GeneratorOptions GeneratorOptionsFromFlags(const std::string& style, int floors, uint64_t seed);

}  // namespace millimap::tools
