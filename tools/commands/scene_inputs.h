#pragma once
// What the `scene` subcommands share: the path of a ground-truth map's label image, and the
// generator's options from the flags.
// Scene files of every kind (floor plan, mesh scene, ROS map) load with LoadSceneMesh from
// sim/scene/io/scene_loader.h.

#include <cstdint>
#include <string>

#include "sim/scene/generator/generator_options.h"

namespace millimap::tools {

// The path of the label image written beside a ground-truth map: "dir/gt.yaml" ->
// "dir/gt_labels.png".
std::string LabelImagePath(const std::string& map_yaml_path);

// The generator's options for a building of `style` ("office" or "rooms"), `floors` floors
// and `seed`. A bad style or floor count is an InputError naming the flag ('--style',
// '--floors').
GeneratorOptions GeneratorOptionsFromFlags(const std::string& style, int floors, uint64_t seed);

}  // namespace millimap::tools
