#pragma once
// The mesh material table as YAML (example with every key explained:
// configs/mesh_materials.yaml):
//   default: stud_wall            # optional
//   rules:
//     - {pattern: "*glass*", construction: glass_pane}

#include <string>

#include "sim/core/config_node.h"
#include "sim/scene/mesh_import.h"

namespace millimap::config {

// Reads the table at `path`; an InputError naming the file, line and key for a bad one.
MeshMaterialTable LoadMeshMaterialTable(const std::string& path);
// The same from a parsed node (for files that embed a table).
MeshMaterialTable ParseMeshMaterialTable(const ConfigNode& node);

}  // namespace millimap::config
