// `millimap scene raster --scene scene.yaml --resolution 0.1 --out gt.yaml`: the scene's
// ground truth as a ROS map (gt.yaml + gt.pgm) and a semantic-class image gt_labels.png
// (SemanticClass values, 255 = none).

#include <memory>
#include <string>

#include "sim/core/atomic_file.h"
#include "sim/core/error.h"
#include "sim/core/image_io.h"
#include "sim/core/log.h"
#include "sim/core/ros_map_io.h"
#include "sim/scene/io/scene_loader.h"
#include "sim/scene/truth/ground_truth.h"
#include "tools/commands/commands.h"
#include "tools/commands/scene_inputs.h"
#include "tools/config/construction_config.h"

namespace millimap::tools {

void AddSceneRasterCommand(CLI::App& app, CommandContext& /*context*/) {
  CLI::App* scene = CommandGroup(app, "scene", "Scenes: generate, import, raster and show");
  CLI::App* cmd = scene->add_subcommand(
      "raster", "Ground-truth occupancy (ROS map) and semantic labels of a scene");
  struct Flags {
    std::string scene, out, constructions;
    GroundTruthOptions options;
  };
  auto flags = std::make_shared<Flags>();
  cmd->add_option("--scene", flags->scene, "Floor-plan YAML")->required();
  cmd->add_option("--out", flags->out,
                  "ROS map YAML to write; the image and <stem>_labels.png go beside it")
      ->required();
  cmd->add_option("--resolution", flags->options.resolution, "Cell size, m")->capture_default_str();
  cmd->add_option("--band-min", flags->options.band_min_z, "Lowest height of the slice band, m")
      ->capture_default_str();
  cmd->add_option("--band-max", flags->options.band_max_z, "Highest height of the slice band, m")
      ->capture_default_str();
  cmd->add_option("--margin", flags->options.margin, "Border around the scene, m")
      ->capture_default_str();
  cmd->add_option("--constructions", flags->constructions,
                  "Construction library YAML (default: the bundled configs/constructions.yaml)");
  cmd->callback([flags] {
    std::string error;
    if (!flags->options.IsValid(&error))
      ThrowInputError("--" + error.substr(0, error.find(':')), error);
    const TriangleMesh mesh = LoadSceneMesh(
        flags->scene, config::LoadSceneConstructionLibrary(flags->scene, flags->constructions));
    const GroundTruth truth = RasteriseGroundTruth(mesh, flags->options);
    SaveRosMap(flags->out, truth.occupancy);
    const std::string labels = LabelImagePath(flags->out);
    WriteImage(labels, truth.labels);
    MM_LOG_INFO("{}: {} triangles -> {}; labels {}", flags->scene, mesh.num_triangles(),
                truth.occupancy.ToString(), labels);
  });
}

}  // namespace millimap::tools
