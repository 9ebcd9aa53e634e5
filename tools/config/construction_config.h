#pragma once
// The library of constructions (walls, doors, panes, furniture: stacks of ITU-R P.2040 layers
// with lidar surface properties), read from YAML; the bundled one is configs/constructions.yaml,
// whose header documents every key.
//
// Every error is an InputError naming file, line and key, e.g.
//   configs/constructions.yaml:31: key 'constructions.stud_wall.layers[1].material': unknown
//   material 'brick'; ITU-R P.2040 defines it only below 40-60 GHz ... (known: concrete, ...)

#include <string>

#include "sim/core/config_node.h"
#include "sim/scene/model/construction.h"

namespace millimap::config {

// Parses the construction library at `path`.
ConstructionLibrary LoadConstructionLibrary(const std::string& path);

// Parses an already loaded document (for tests and embedded configs).
ConstructionLibrary ParseConstructionLibrary(const ConfigNode& root);

// The bundled library, BundledConfig("constructions.yaml").
ConstructionLibrary LoadBundledConstructionLibrary();

// The library at `path`, or the bundled one when `path` is empty (a command's --constructions).
ConstructionLibrary LoadConstructionLibraryOrBundled(const std::string& path);

// The library a scene is built of: the one at `path` (a command's --constructions) when given,
// else the scene's own (a floor plan's `constructions` key), else the bundled one.
ConstructionLibrary LoadSceneConstructionLibrary(const std::string& scene_path,
                                                 const std::string& path = "");

// The library as YAML that LoadConstructionLibrary reads back (spreads left out: what a
// generated building writes beside its floors).
std::string ConstructionLibraryToYaml(const ConstructionLibrary& library);

}  // namespace millimap::config
