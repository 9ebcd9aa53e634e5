// millimap scene import --mesh FILE --materials TABLE.yaml --out scene.yaml: checks that the mesh
// loads and that every construction its table picks is in the library, then writes a mesh-scene
// YAML (sim/scene/mesh_scene_io.h) that LoadSceneMesh and every scene-taking command read.

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "sim/core/error.h"
#include "sim/scene/mesh_import.h"
#include "sim/scene/mesh_scene_io.h"
#include "tools/commands/commands.h"
#include "tools/config/construction_config.h"
#include "tools/config/mesh_material_config.h"

namespace millimap::tools {
namespace {

struct SceneImportMeshFlags {
  std::string mesh;
  std::string materials;
  std::string out;
  std::string up_axis = "z";
  double scale = 1.0;
  std::string constructions;  // empty: the bundled library
};

void RunSceneImportMesh(const SceneImportMeshFlags& flags) {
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
  const ConstructionLibrary library = flags.constructions.empty()
                                          ? config::LoadBundledConstructionLibrary()
                                          : config::LoadConstructionLibrary(flags.constructions);
  TriangleMesh mesh = LoadMesh(flags.mesh, table, options);
  AssignSemanticClasses(library, flags.materials, &mesh);
  SaveMeshScene(flags.out, flags.mesh, flags.materials, options);
  std::printf("wrote %s: %zu triangles, %zu elements, %zu constructions\n", flags.out.c_str(),
              mesh.num_triangles(), mesh.element_ids.size(), mesh.construction_names.size());
}

}  // namespace

void AddSceneImportMeshCommand(CLI::App& app, CommandContext& /*context*/) {
  CLI::App* scene = CommandGroup(app, "scene", "Scenes: generate, import and inspect them");
  CLI::App* cmd = scene->add_subcommand(
      "import", "Make a scene from a mesh file (OBJ, PLY, glTF, STL, ...: whatever assimp reads) "
                "and a mesh material table");
  auto flags = std::make_shared<SceneImportMeshFlags>();
  cmd->add_option("--mesh", flags->mesh, "Mesh file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--materials", flags->materials,
                  "Mesh material table: part names -> constructions (e.g. "
                  "configs/mesh_materials.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", flags->out, "Scene YAML to write")->required();
  cmd->add_option("--up-axis", flags->up_axis, "The mesh file's up axis (glTF: y)")
      ->check(CLI::IsMember({"z", "y"}))
      ->capture_default_str();
  cmd->add_option("--scale", flags->scale, "File units to metres (0.001 for millimetres)")
      ->capture_default_str();
  cmd->add_option("--constructions", flags->constructions,
                  "Construction library (default: the bundled configs/constructions.yaml)")
      ->check(CLI::ExistingFile);
  cmd->callback([flags] { RunSceneImportMesh(*flags); });
}

}  // namespace millimap::tools
