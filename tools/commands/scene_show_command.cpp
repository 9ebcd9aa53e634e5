// `millimap scene show --scene scene.yaml --out top.png`: a top view of the scene coloured by
// semantic class, with a legend.

#include <memory>
#include <string>

#include "sim/core/atomic_file.h"
#include "sim/core/image_io.h"
#include "sim/core/log.h"
#include "sim/scene/drawing/top_view.h"
#include "sim/scene/io/scene_loader.h"
#include "sim/scene/truth/ground_truth.h"
#include "tools/cli/number_checks.h"
#include "tools/commands/commands.h"
#include "tools/config/construction_config.h"

namespace millimap::tools {

void AddSceneShowCommand(CLI::App& app, CommandContext& /*context*/) {
  CLI::App* scene = CommandGroup(app, "scene", "Scenes: generate, import, raster and show");
  CLI::App* cmd = scene->add_subcommand("show", "Top view of a scene coloured by class (PNG)");
  struct Flags {
    std::string scene, out, constructions;
    GroundTruthOptions options;
    int scale = 2;
  };
  auto flags = std::make_shared<Flags>();
  cmd->add_option("--scene", flags->scene, "Floor-plan YAML")->required();
  cmd->add_option("--out", flags->out, "PNG to write")->required();
  cmd->add_option("--resolution", flags->options.resolution, "Cell size, m")->capture_default_str();
  cmd->add_option("--band-min", flags->options.band_min_z, "Lowest height of the slice band, m")
      ->capture_default_str();
  cmd->add_option("--band-max", flags->options.band_max_z, "Highest height of the slice band, m")
      ->capture_default_str();
  cmd->add_option("--scale", flags->scale, "Image pixels per cell")
      ->capture_default_str()
      ->check(Between(1, 16));
  cmd->add_option("--constructions", flags->constructions,
                  "Construction library YAML (default: the bundled configs/constructions.yaml)");
  cmd->callback([flags] {
    const TriangleMesh mesh = LoadSceneMesh(
        flags->scene, config::LoadSceneConstructionLibrary(flags->scene, flags->constructions));
    const cv::Mat picture = RenderTopView(RasteriseGroundTruth(mesh, flags->options), flags->scale);
    WriteImage(flags->out, picture);
    MM_LOG_INFO("{}: top view {} x {} px -> {}", flags->scene, picture.cols, picture.rows,
                flags->out);
  });
}

}  // namespace millimap::tools
